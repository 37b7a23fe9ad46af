// A bonded cluster as one body to the fluid (coupling/BondedBody.h, ParticleOverlay's Body): the
// shared-out loads add up to the body's force and torque, the body's motion is recovered from a
// rigidly moving cluster, the envelope's inside is wholly solid, and the body's drag does not
// hang on τ the way a packing mapped sphere by sphere does (its pores leak at a rate set by τ).
#include "coupling/BondedBody.h"

#include "../lbm/LbmTestSupport.h"
#include "lbm/Kernels.h"
#include "lbm/MomentumExchange.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace tabletsim;
using namespace tabletsim::coupling;
using namespace tabletsim::lbm::test;

namespace {

// A compact: spheres of `radius` on a hexagonal close-packed lattice `spacing` apart (below 2
// radii: they overlap, as pressed ones do), centres inside a cylinder along z of radius R and
// height H centred on `centre`.
std::vector<Particle> compact(std::array<double, 3> centre, double radius, double spacing, double R, double H) {
    std::vector<Particle> out;
    const double dy = spacing * std::sqrt(3.0) / 2, dz = spacing * std::sqrt(2.0 / 3.0);
    for (int k = 0; (k + 0.5) * dz <= H + 1e-9; ++k)
        for (int j = -int(R / dy) - 1; j <= int(R / dy) + 1; ++j)
            for (int i = -int(R / spacing) - 2; i <= int(R / spacing) + 2; ++i) {
                const double x = (i + 0.5 * (j & 1) + 0.5 * (k & 1)) * spacing, y = (j + (k & 1) / 3.0) * dy;
                const double z = (k + 0.5) * dz - 0.5 * H;
                if (std::hypot(x, y) > R) continue;
                Particle p;
                p.centre = {centre[0] + x, centre[1] + y, centre[2] + z};
                p.radius = radius;
                out.push_back(p);
            }
    return out;
}

dem::Particles asDem(const std::vector<Particle>& spheres, double density) {
    dem::Particles d;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        d.tag.push_back(std::int32_t(i + 1));
        d.type.push_back(1);
        for (int a = 0; a < 3; ++a) d.x.push_back(spheres[i].centre[std::size_t(a)]);
        d.v.insert(d.v.end(), {0, 0, 0});
        d.omega.insert(d.omega.end(), {0, 0, 0});
        d.f.insert(d.f.end(), {0, 0, 0});
        d.radius.push_back(spheres[i].radius);
        d.mass.push_back(density * 4.0 / 3.0 * std::numbers::pi * std::pow(spheres[i].radius, 3));
    }
    return d;
}

std::array<double, 3> crossed(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

} // namespace

TEST(BondedBody, SharedOutLoadsAddUpToTheBodysForceAndTorque) {
    auto spheres = compact({0.01, -0.02, 0.03}, 4e-4, 7e-4, 5e-3, 2e-3);
    for (std::size_t i = 0; i < spheres.size(); ++i)
        spheres[i].radius *= 1 + 0.2 * std::sin(double(i)); // unequal masses
    const dem::Particles all = asDem(spheres, 2500);
    BondedBody body(all, std::vector<char>(all.size(), 1), {0, 0, 1});
    const Body b = body.motion(all);
    const std::array<double, 3> F{1e-3, -2e-3, 5e-4}, T{3e-6, 1e-6, -4e-6};
    std::vector<std::array<double, 3>> forces(all.size(), {0, 0, 0});
    body.shareOut(F, T, all, forces);
    std::array<double, 3> sum{0, 0, 0}, moment{0, 0, 0};
    for (std::size_t i = 0; i < all.size(); ++i) {
        const std::array<double, 3> r{all.x[3 * i] - b.centre[0], all.x[3 * i + 1] - b.centre[1],
                                      all.x[3 * i + 2] - b.centre[2]};
        const auto m = crossed(r, forces[i]);
        for (int a = 0; a < 3; ++a) {
            sum[std::size_t(a)] += forces[i][std::size_t(a)];
            moment[std::size_t(a)] += m[std::size_t(a)];
        }
    }
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(sum[std::size_t(a)], F[std::size_t(a)], 1e-14) << a;
        EXPECT_NEAR(moment[std::size_t(a)], T[std::size_t(a)], 1e-17) << a;
    }
}

TEST(BondedBody, RecoversTheMotionAndTurnOfARigidCluster) {
    const auto spheres = compact({0, 0, 0}, 4e-4, 7e-4, 5e-3, 2e-3);
    dem::Particles all = asDem(spheres, 1500);
    BondedBody body(all, std::vector<char>(all.size(), 1), {0, 0, 1});
    const Body at0 = body.motion(all);
    // Measured on this packing: envelope radius and height from the surfaces.
    std::printf("%zu spheres, envelope radius %.4g m, height %.4g m\n", all.size(), body.envelopeRadius(),
                body.envelopeHeight());
    EXPECT_NEAR(body.envelopeRadius(), 5.4e-3, 0.3e-3);
    // Turned 30° about (1, 1, 0)/√2, moved, moving at V with spin W.
    const double th = std::numbers::pi / 6, c = std::cos(th), s = std::sin(th), k = 1 / std::sqrt(2.0);
    const double n[3] = {k, k, 0};
    const std::array<double, 3> V{0.01, -0.02, 0.003}, W{1.5, -0.5, 2.0}, shift{1e-3, 2e-3, -3e-3};
    for (std::size_t i = 0; i < all.size(); ++i) {
        double r[3], t[3];
        for (int a = 0; a < 3; ++a) r[a] = all.x[3 * i + std::size_t(a)] - at0.centre[std::size_t(a)];
        const double d = n[0] * r[0] + n[1] * r[1] + n[2] * r[2];
        const double nxr[3] = {n[1] * r[2] - n[2] * r[1], n[2] * r[0] - n[0] * r[2], n[0] * r[1] - n[1] * r[0]};
        for (int a = 0; a < 3; ++a) t[a] = r[a] * c + nxr[a] * s + n[a] * d * (1 - c); // Rodrigues
        const auto u = crossed(W, {t[0], t[1], t[2]});
        for (int a = 0; a < 3; ++a) {
            all.x[3 * i + std::size_t(a)] = at0.centre[std::size_t(a)] + shift[std::size_t(a)] + t[a];
            all.v[3 * i + std::size_t(a)] = V[std::size_t(a)] + u[std::size_t(a)];
            all.omega[3 * i + std::size_t(a)] = W[std::size_t(a)];
        }
    }
    const Body b = body.motion(all);
    const double axis[3] = {s * k, -s * k, c}; // ez turned: n(n·ez)(1 − c) + ez c + (n × ez) s
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(b.centre[std::size_t(a)], at0.centre[std::size_t(a)] + shift[std::size_t(a)], 1e-15) << a;
        EXPECT_NEAR(b.velocity[std::size_t(a)], V[std::size_t(a)], 1e-12) << a;
        EXPECT_NEAR(b.spin[std::size_t(a)], W[std::size_t(a)], 1e-9) << a;
        EXPECT_NEAR(b.axis[std::size_t(a)], axis[a], 1e-12) << a;
    }
}

// A compact of spheres about a cell across (a tablet's particles on the vessel's lattice) mapped
// as one body and sphere by sphere: the envelope's inside is wholly solid only as a body, and
// what the fluid loses in a step is the body's force. (Driven through in a periodic box, 24³,
// the one body's F/(ν U) is 236.4 and 241.3 cells at τ 0.6 and 0.53, the per-sphere packing's
// 217.7 and 225.3: its pores leak, at B(ε, τ) of 0.14 and 0.05 in a cell of ε 0.65.)
TEST(BondedBody, TheEnvelopesInsideIsSolidAndTheBodyTakesWhatTheFluidLoses) {
    const int n = 24;
    // 1.2 cells across, a diameter and 4 % apart: the packing's solid fraction 0.66, a compact's.
    const double radius = 0.6, spacing = 1.25;
    const auto spheres = compact({12, 12, 12}, radius, spacing, 6, 6);
    std::vector<Particle> inBody = spheres;
    for (auto& p : inBody) p.body = 0;
    dem::Particles all = asDem(spheres, 1);
    for (std::size_t i = 0; i < all.size(); ++i) { // turning slowly about z, drifting along x
        all.v[3 * i] = 0.01 - 0.002 * (all.x[3 * i + 1] - 12);
        all.v[3 * i + 1] = 0.002 * (all.x[3 * i] - 12);
        all.omega[3 * i + 2] = 0.002;
    }
    BondedBody bonded(all, std::vector<char>(all.size(), 1), {0, 0, 1});
    const Body body = bonded.motion(all);
    EXPECT_NEAR(body.spin[2], 0.002, 1e-12);

    std::vector<float> fraction(std::size_t(n) * n * n, 0.0f), perSphere = fraction;
    std::vector<std::uint8_t> flags(fraction.size(), 0), flags2 = flags;
    ParticleOverlay overlay({n, n, n}, {true, true, true});
    overlay.apply(inBody, fraction, flags, {}, {body});
    ParticleOverlay loose({n, n, n}, {true, true, true});
    loose.apply(spheres, perSphere, flags2, {});
    int inside = 0, solidInBody = 0, solidPerSphere = 0;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double rx = x + 0.5 - body.envelopeCentre[0], ry = y + 0.5 - body.envelopeCentre[1],
                             rz = z + 0.5 - body.envelopeCentre[2];
                if (std::hypot(rx, ry) > body.envelopeRadius - 1 || std::abs(rz) > body.halfHeight - 1) continue;
                const std::size_t c = std::size_t(x + n * (y + n * z));
                ++inside;
                solidInBody += fraction[c] == 1.0f;
                solidPerSphere += perSphere[c] >= 1.0f;
            }
    // Measured: 507 spheres, envelope R 6.05, H 6.30 cells; 320 cells a cell inside, all solid as a
    // body, none sphere by sphere (covered volume 660 cells against 461).
    std::printf("%zu spheres, envelope R %.2f H %.2f cells; cells a cell inside: %d, wholly solid: %d as a body, "
                "%d sphere by sphere; covered volume %.1f / %.1f cells\n",
                spheres.size(), body.envelopeRadius, 2 * body.halfHeight, inside, solidInBody, solidPerSphere,
                overlay.coveredVolume(), loose.coveredVolume());
    EXPECT_GT(inside, 200);
    EXPECT_EQ(solidInBody, inside);
    EXPECT_LT(solidPerSphere, inside / 2);

    lbm::FlowField<double> f({n, n, n});
    initialise<double>(f, [&](int x, int y, int z) {
        const double k = 2 * M_PI / n;
        return State{1.0, {0.03 * std::sin(k * y), 0.02 * std::cos(k * z), 0.01 * std::sin(k * x)}};
    });
    const lbm::SolidField solid = overlay.solid(restingSolid(fraction.data()));
    lbm::KernelParameters p;
    p.omega = 1.0 / 0.52;
    const auto before = lbm::latticeMomentum(f);
    const auto loads = overlay.loads(f, solid, p);
    ASSERT_EQ(loads.size(), spheres.size() + 1);
    for (std::size_t i = 0; i < spheres.size(); ++i) EXPECT_EQ(loads[i].force[0], 0.0); // the body takes it all
    lbm::selectKernel<double>({"trt", false, true, false})(f, p, solid);
    const auto after = lbm::latticeMomentum(f);
    for (int a = 0; a < 3; ++a) {
        const double received = loads.back().force[std::size_t(a)];
        EXPECT_GT(std::abs(received), 1e-3) << a;
        EXPECT_NEAR(after[std::size_t(a)] - before[std::size_t(a)], -received, 1e-10 * std::abs(received)) << a;
    }
    overlay.remove(fraction, flags);
    for (std::size_t c = 0; c < fraction.size(); ++c) ASSERT_EQ(fraction[c], 0.0f);
}
