// The tablet's envelope and solid fraction from its particles: the union volume against the
// analytic sphere and lens, the envelope of a packing that fills a known cylinder (with and
// without a stray particle), and the honest fraction against the nominal sum of volumes.
#include "dem/TabletGeometry.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace tabletsim::dem;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double r = 0.5e-3; // m, the particle radius throughout

double sphereVolume(double radius) {
    return 4.0 / 3.0 * pi * radius * radius * radius;
}

// Two equal spheres whose centres are d apart overlap in a lens of π(4r + d)(2r − d)²/12.
double pairUnion(double d) {
    const double lens = d < 2 * r ? pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12 : 0.0;
    return 2 * sphereVolume(r) - lens;
}

TabletEnvelope box(double radius, double bottom, double top) {
    TabletEnvelope env;
    env.radius = radius;
    env.bottom = bottom;
    env.top = top;
    env.height = top - bottom;
    return env;
}

// A pair d apart along a slanted direction, off the grid's symmetry (centred near the origin).
std::vector<double> pairAt(double d) {
    const double ux = 0.48, uy = 0.36, uz = 0.8; // a unit vector
    const double cx = 0.137 * r, cy = -0.291 * r, cz = 0.053 * r;
    return {cx, cy, cz, cx + d * ux, cy + d * uy, cz + d * uz};
}

// A cylinder of radius R and height H (bottom at z = 0) filled ring by ring, layer by layer:
// centres at least `step` apart around each ring and from ring to ring, the layers evenly
// between the faces at least `step` apart; the outer ring and the two face
// layers sit up to `back` inside the wall and faces at random, as a packing does.
std::vector<double> ringPacking(double R, double H, double step, double back, unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> x;
    const int layers = static_cast<int>(std::floor((H - 2 * r) / step)) + 1;
    for (int l = 0; l < layers; ++l) {
        const double z = r + l * (H - 2 * r) / (layers - 1);
        for (int ring = 0; R - r - ring * step > 0; ++ring) {
            const double rho = R - r - ring * step;
            // As many as fit with neighbouring centres (chords) at least `step` apart.
            const int m = step < 2 * rho ? static_cast<int>(std::floor(pi / std::asin(step / (2 * rho)))) : 1;
            const double phase = 2 * pi * u(g);
            for (int k = 0; k < m; ++k) {
                const double a = phase + 2 * pi * k / m;
                const double rr = ring == 0 ? rho - back * u(g) : rho;
                const double zz = l == 0 ? z + back * u(g) : l == layers - 1 ? z - back * u(g) : z;
                x.insert(x.end(), {rr * std::cos(a), rr * std::sin(a), zz});
            }
        }
    }
    return x;
}

double maxRadialExtent(const std::vector<double>& x, const std::vector<double>& radius) {
    double e = 0;
    for (std::size_t i = 0; i < radius.size(); ++i) e = std::max(e, std::hypot(x[3 * i], x[3 * i + 1]) + radius[i]);
    return e;
}

} // namespace

// Measured over 100 random placements and centre distances 0.1–1.9 r: the relative error of
// the pair's union is at most 1.05 % (rms 0.29 %) at the default spacing r/8, 0.27 % (rms
// 0.07 %) at r/16; at r/4 it is 4 %. The bounds below are those maxima with some margin.
TEST(TabletGeometry, OverlappingPairMatchesTheLensFormula) {
    const std::vector<double> radius{r, r};
    const TabletEnvelope env = box(4 * r, -3 * r, 4 * r);
    for (double d : {0.2 * r, 1.0 * r, 1.6 * r}) {
        const double exact = pairUnion(d);
        EXPECT_NEAR(unionVolumeInside(pairAt(d), radius, {}, env) / exact, 1.0, 0.015) << "d/r = " << d / r;
        EXPECT_NEAR(unionVolumeInside(pairAt(d), radius, {}, env, r / 16) / exact, 1.0, 0.004) << "d/r = " << d / r;
    }
}

// Measured over 100 random centres: at most 1.46 % (rms 0.34 %) at r/8, 0.31 % at r/16.
TEST(TabletGeometry, SingleSphereInsideABigEnvelope) {
    const std::vector<double> x{0.21 * r, -0.37 * r, 0.11 * r}, radius{r};
    const TabletEnvelope env = box(3 * r, -3 * r, 3 * r);
    const UnionSample s = sampleUnionInside(x, radius, {}, env);
    EXPECT_DOUBLE_EQ(s.spacing, r / 8); // 6r across: the default spacing fits whole cells
    EXPECT_NEAR(s.volume / sphereVolume(r), 1.0, 0.02);
    EXPECT_NEAR(unionVolumeInside(x, radius, {}, env, r / 16) / sphereVolume(r), 1.0, 0.005);
    EXPECT_NEAR(s.envelopeVolume, pi * 9 * r * r * 6 * r, 1e-12 * s.envelopeVolume);
    EXPECT_NEAR(s.fraction, sphereVolume(r) / s.envelopeVolume, 0.02 * s.fraction);
    // Cut by the envelope, only the part inside counts: the half above z = 0 of a sphere at 0.
    const std::vector<double> centred{0, 0, 0};
    EXPECT_NEAR(unionVolumeInside(centred, radius, {}, box(3 * r, 0, 3 * r)) / (0.5 * sphereVolume(r)), 1.0, 0.02);
}

// Radius 5 mm, height 6 mm: the envelope within a fraction of a radius of the true cylinder
// (the wall and face particles sit up to 0.2 r inside it); a stray far out moves it by nothing
// a radius notices, while the largest radial extent doubles.
TEST(TabletGeometry, EnvelopeOfAFilledCylinderIgnoresAStray) {
    const double R = 5e-3, H = 6e-3;
    for (unsigned seed : {1u, 2u, 3u}) {
        std::vector<double> x = ringPacking(R, H, 1.8 * r, 0.2 * r, seed);
        std::vector<double> radius(x.size() / 3, r);
        const TabletEnvelope env = envelopeFromSurfaces(x, radius, {});
        EXPECT_NEAR(env.radius, R, 0.25 * r) << "seed " << seed;
        EXPECT_NEAR(env.bottom, 0.0, 0.25 * r) << "seed " << seed;
        EXPECT_NEAR(env.height, H, 0.5 * r) << "seed " << seed;
        EXPECT_DOUBLE_EQ(env.binSize, 2 * r);
        EXPECT_GT(env.sideBins, 100u); // about 2πR/2r sectors × H/2r height bins
        EXPECT_GT(env.faceBins, 20u);
        EXPECT_LE(maxRadialExtent(x, radius), R * (1 + 1e-12));

        x.insert(x.end(), {2 * R, 0, H / 2}); // far outside the wall
        x.insert(x.end(), {0, r, H + 6 * r}); // and one high above the top face
        radius.resize(x.size() / 3, r);
        const TabletEnvelope stray = envelopeFromSurfaces(x, radius, {});
        EXPECT_NEAR(stray.radius, env.radius, 0.02 * r) << "seed " << seed;
        EXPECT_NEAR(stray.height, env.height, 0.02 * r) << "seed " << seed;
        EXPECT_GT(maxRadialExtent(x, radius), 2 * R);

        // Excluded, the strays are not seen at all.
        std::vector<char> include(radius.size(), 1);
        include[radius.size() - 1] = include[radius.size() - 2] = 0;
        const TabletEnvelope without = envelopeFromSurfaces(x, radius, include);
        EXPECT_DOUBLE_EQ(without.radius, env.radius);
        EXPECT_DOUBLE_EQ(without.top, env.top);
    }
}

// The nominal fraction counts each overlap twice; with no overlap the two agree. The pair in a
// big envelope gives it exactly: honest / nominal = 1 − V_lens / 2V.
TEST(TabletGeometry, HonestBelowNominalOnlyWhenSpheresOverlap) {
    const std::vector<double> radius{r, r};
    const TabletEnvelope env = box(4 * r, -3 * r, 4 * r);
    for (double d : {1.0 * r, 1.6 * r}) {
        const SolidFraction f = solidFraction(pairAt(d), radius, {}, env);
        EXPECT_NEAR(f.nominal, 2 * sphereVolume(r) / env.volume(), 1e-12);
        EXPECT_NEAR(f.honest / f.nominal, pairUnion(d) / (2 * sphereVolume(r)), 0.015) << "d/r = " << d / r;
        EXPECT_LT(f.honest, f.nominal);
    }
    const SolidFraction apart = solidFraction(pairAt(2.2 * r), radius, {}, env);
    EXPECT_NEAR(apart.honest / apart.nominal, 1.0, 0.015);

    // A packing: 1.8 r apart the neighbours overlap, 2 r apart they touch. The sampling error
    // averages over the 450 spheres (measured honest / nominal − 1 = +0.19 % at 2 r, the layers
    // all lying alike on the grid); at 1.8 r honest / nominal = 0.985.
    const double R = 5e-3, H = 6e-3;
    const std::vector<double> touching = ringPacking(R, H, 2 * r, 0, 1);
    const std::vector<double> pressed = ringPacking(R, H, 1.8 * r, 0, 1);
    const TabletEnvelope cylinder = box(R, 0, H);
    const SolidFraction t = solidFraction(touching, std::vector<double>(touching.size() / 3, r), {}, cylinder);
    const SolidFraction p = solidFraction(pressed, std::vector<double>(pressed.size() / 3, r), {}, cylinder);
    EXPECT_NEAR(t.honest / t.nominal, 1.0, 0.004);
    EXPECT_LT(p.honest / p.nominal, 0.995); // below by more than the sampling error
    EXPECT_NEAR(t.unionVolume, t.honest * cylinder.volume(), 0.002 * t.unionVolume);
}

TEST(TabletGeometry, RefusesWhatItCannotMeasure) {
    const std::vector<double> x{0, 0, 0}, radius{r};
    EXPECT_THROW(envelopeFromSurfaces(x, radius, {0}), tabletsim::Error);
    EXPECT_THROW(envelopeFromSurfaces({0, 0}, radius, {}), tabletsim::Error);
    EXPECT_THROW(unionVolumeInside(x, radius, {}, box(r, 0, 0)), tabletsim::Error);
}
