// The paddle's torque checked against the lattice's own books (issue 12): a bar turning as a
// PSM solid (the kernel's spin path, as the paddle) inside a resting PSM wall, from rest.
// 1. Each solid cell's momentum exchange (psmLoad) is what that cell's collision changes of its
//    momentum in the step — the kernel and the exchange share one solid weight and one
//    covered-cell rule.
// 2. The liquid's angular momentum changes in a step by exactly the torque of the partly covered
//    cells' solid term plus the torque along the links into wholly covered cells (linkTorque) —
//    also with the deep wall cells skipped, as the vessel runs.
#include "LbmTestSupport.h"
#include "lbm/MomentumExchange.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace tabletsim::lbm;
using namespace tabletsim::lbm::test;

namespace {

constexpr int nxy = 40, nz = 6;
constexpr double axis = 0.5 * nxy, wallRadius = 17.0, halfLength = 9.0, halfWidth = 2.2;

// Fraction of cell column (x, y) inside `inside(X, Y)` (axis-centred coordinates), 8 × 8 samples.
template <class F>
double columnFraction(int x, int y, F inside) {
    int in = 0;
    for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b) in += inside(x + (a + 0.5) / 8 - axis, y + (b + 0.5) / 8 - axis);
    return in / 64.0;
}

struct Scene {
    std::vector<float> wall, fraction;
    std::vector<std::uint8_t> flags;
    std::vector<std::size_t> solidCells, coveredCells;

    Scene() : wall(std::size_t(nxy) * nxy * nz), fraction(wall.size()), flags(wall.size()) {
        for (int z = 0; z < nz; ++z)
            for (int y = 0; y < nxy; ++y)
                for (int x = 0; x < nxy; ++x)
                    wall[index(x, y, z)] =
                        float(columnFraction(x, y, [](double X, double Y) { return std::hypot(X, Y) > wallRadius; }));
    }
    static std::size_t index(int x, int y, int z) { return std::size_t(x) + std::size_t(nxy) * (y + std::size_t(nxy) * z); }

    // The bar at `angle` over the wall; its cells turn (SolidField::spin).
    void place(double angle) {
        const double c = std::cos(angle), s = std::sin(angle);
        const auto bar = [&](double X, double Y) {
            return std::abs(c * X + s * Y) < halfLength && std::abs(-s * X + c * Y) < halfWidth;
        };
        solidCells.clear();
        coveredCells.clear();
        for (int y = 0; y < nxy; ++y)
            for (int x = 0; x < nxy; ++x) {
                const double e = columnFraction(x, y, bar);
                for (int z = 0; z < nz; ++z) {
                    const std::size_t i = index(x, y, z);
                    fraction[i] = std::min(1.0f, wall[i] + float(e));
                    flags[i] = e > 0 ? solidTurning : 0;
                    if (fraction[i] > 0) solidCells.push_back(i);
                    if (fraction[i] >= 1) coveredCells.push_back(i);
                }
            }
        markSolidInterior(fraction, {nxy, nxy, nz}, flags, {0, 0, 0}, {nxy, nxy, nz});
    }
    SolidField solid(double omega, SolidWeighting weighting, double covered) const {
        SolidField s;
        s.weighting = weighting;
        s.coveredRelaxation = covered;
        s.fraction = fraction.data();
        s.flags = flags.data();
        s.spin.omega = omega;
        s.spin.axis[0] = s.spin.axis[1] = axis;
        return s;
    }
};

struct Worst {
    double exchange = 0;  // per cell: |Δj − exchange| / largest |exchange| of the step
    double identity = 0;  // |ΔL − torque| / |torque on the liquid by the bar|
    double barTorque = 0; // on the liquid, last step checked
};

template <class T>
Worst run(const char* collision, bool les, double tau, bool skipDeepWall, SolidWeighting weighting, double covered) {
    Scene scene;
    FlowField<T> field({nxy, nxy, nz});
    KernelParameters p;
    p.omega = 1.0 / tau;
    p.smagorinsky = les ? 0.14 : 0.0;
    const auto kernel = selectKernel<T>({collision, les, true, false});
    const double omega = 0.05 / halfLength; // tip at 0.05 lattice units
    scene.place(0);
    std::vector<RowSpan> rows;
    if (skipDeepWall) { // the bar never reaches the wall: the deep wall cells stay the same
        rows = liveRows(scene.fraction, scene.flags, {nxy, nxy, nz});
        p.rows = rows.data();
    }
    Worst worst;
    std::vector<std::size_t> updated; // the solid cells the step updates
    double angle = 0;
    for (int step = 0; step < 240; ++step) {
        scene.place(angle);
        const SolidField solid = scene.solid(omega, weighting, covered);
        const bool check = step >= 40 && step % 50 == 0;
        std::vector<double> before; // per updated solid cell: momentum, and the exchange on the solid
        SolidLoad all;
        double lBefore = 0;
        if (check) {
            lBefore = liquidAngularMomentum(field, solid, axis, axis, 0, nz);
            all = psmLoad(field, scene.solidCells, solid, p, axis, axis);
            updated.clear();
            for (const std::size_t c : scene.solidCells) {
                const int x = int(c % nxy), y = int((c / nxy) % nxy), z = int(c / (nxy * nxy));
                // A skipped deep wall cell makes no exchange: it keeps its slots (KernelParameters::rows).
                if (p.rows && (x < p.rows[y + nxy * z].begin || x >= p.rows[y + nxy * z].end)) continue;
                updated.push_back(c);
                double rho, j[3];
                field.arrivingRow(y, z).moments(x, rho, j);
                const SolidLoad one = psmLoad(field, {c}, solid, p, axis, axis);
                before.insert(before.end(), {j[0], j[1], j[2], one.force[0], one.force[1], one.force[2]});
            }
        }
        kernel(field, p, solid);
        angle += omega;
        if (!check) continue;
        // 1. What each solid cell sent out (arriving at its neighbours) against what it read.
        double largest = 0, error = 0;
        for (std::size_t k = 0; k < updated.size(); ++k) {
            const std::size_t c = updated[k];
            const int x = int(c % nxy), y = int((c / nxy) % nxy), z = int(c / (nxy * nxy));
            double j[3] = {0, 0, 0};
            for (int i = 0; i < D3Q19::q; ++i) {
                const double g = double(field.arriving(i, field.wrap(x + D3Q19::cx[i], 0),
                                                       field.wrap(y + D3Q19::cy[i], 1), field.wrap(z + D3Q19::cz[i], 2)));
                j[0] += D3Q19::cx[i] * g;
                j[1] += D3Q19::cy[i] * g;
                j[2] += D3Q19::cz[i] * g;
            }
            const double* b = before.data() + 6 * k;
            for (int a = 0; a < 3; ++a) {
                largest = std::max(largest, std::abs(b[3 + a]));
                error = std::max(error, std::abs((j[a] - b[a]) + b[3 + a])); // the fluid gains −(load on the solid)
            }
        }
        worst.exchange = std::max(worst.exchange, error / largest);
        // 2. The liquid's books.
        const double lAfter = liquidAngularMomentum(field, solid, axis, axis, 0, nz);
        const double links = linkTorque(field, scene.coveredCells, solid, axis, axis, 0, nz);
        const double torque = -all.torqueZPartial + links;
        worst.barTorque = -all.torqueZ;
        worst.identity = std::max(worst.identity, std::abs((lAfter - lBefore) - torque) / std::abs(worst.barTorque));
    }
    return worst;
}

} // namespace

// Measured over the six scenes (fp64): the exchange to ≤ 3.1e-14 of the largest cell's, the books
// to ≤ 1.3e-11 of the bar's torque; fp32 ≤ 1.1e-5 and ≤ 4.3e-5. Bounds: 1e-12 and 1e-10 (fp64),
// 1e-4 and 2e-4 (fp32), a few times the largest measured; B = ε in the kernel alone gives 2–7.6.
TEST(MomentumBudget, ExchangeIsTheCollisionsMomentumChangeAndTheLiquidsBooksClose) {
    using W = SolidWeighting;
    struct Case {
        const char* collision;
        bool les;
        double tau;
        bool skip;
        W weighting = W::nobleTorczynski;
        double covered = defaultCoveredRelaxation;
    };
    for (const Case k : {Case{"trt", true, 0.505, false}, Case{"trt", true, 0.505, true}, Case{"bgk", false, 0.6, true},
                         Case{"regularized", true, 0.501, true}, Case{"trt", true, 0.505, true, W::localTau, 0.25},
                         Case{"trt", true, 0.505, true, W::volumeFraction, 1.0}}) {
        const Worst d = run<double>(k.collision, k.les, k.tau, k.skip, k.weighting, k.covered);
        const Worst f = run<float>(k.collision, k.les, k.tau, k.skip, k.weighting, k.covered);
        std::printf("%s%s tau %.3f%s, %s, covered %.2f: exchange error %.2e (fp64) %.2e (fp32) of the largest cell's; "
                    "books %.2e (fp64) %.2e (fp32) of the bar's torque %.3e\n",
                    k.collision, k.les ? " + LES" : "", k.tau, k.skip ? ", deep wall skipped" : "",
                    solidWeightingNames[std::size_t(k.weighting)].data(), k.covered, d.exchange, f.exchange, d.identity,
                    f.identity, d.barTorque);
        EXPECT_GT(std::abs(d.barTorque), 0.0);
        EXPECT_LT(d.exchange, 1e-12) << k.collision;
        EXPECT_LT(d.identity, 1e-10) << k.collision;
        EXPECT_LT(f.exchange, 1e-4) << k.collision;
        EXPECT_LT(f.identity, 2e-4) << k.collision;
    }
}
