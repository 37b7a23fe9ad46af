// Moving PSM solids. Circular Couette flow through the rotating-solid path: an inner cylinder of PSM cells moving
// with u_s = ω × r inside a fixed outer one; the steady u_θ(r) = ω R_i² (R_o²/r − r)/(R_o² − R_i²),
// and the torque per unit length on each cylinder, 4πμω R_i² R_o²/(R_o² − R_i²), by momentum exchange
// (what spinUpFlow's paddle torque rests on).
#include "LbmTestSupport.h"
#include "lbm/MomentumExchange.h"
#include "lbm/MovingSolid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

using namespace tabletsim::lbm;
using namespace tabletsim::lbm::test;

namespace {

// Fraction of the cell (x, y) (unit square at integer corner) with r < R, by 16 × 16 samples.
double insideCircle(int x, int y, double cx, double cy, double R) {
    int in = 0;
    for (int a = 0; a < 16; ++a)
        for (int b = 0; b < 16; ++b) in += std::hypot(x + (a + 0.5) / 16 - cx, y + (b + 0.5) / 16 - cy) < R;
    return in / 256.0;
}

} // namespace

TEST(RotatingCylinder, CouetteProfileWithinTwoPercentAt40CellsAcrossTheGap) {
    const double Ri = 20.3, Ro = 60.3, tipSpeed = 0.05, omega = tipSpeed / Ri, tau = 1.0;
    // 5.7 cells of solid beyond R_o at each edge of the periodic box. With 1.7 the wall there was
    // two wholly covered cells, neither interior, so neither damped (coveredRelaxation): they
    // passed the wall's shear on to the liquid's periodic image, and the outer torque came out
    // 22 % low (T_i + T_o = −0.21 of the exact torque). 2.7, 3.7, 4.7 cells left −5.8e-3,
    // −7.4e-4, −9.5e-5 of it.
    const int n = 2 * int(Ro + 6);
    const double c = 0.5 * n; // axis at the box centre
    FlowField<double> field({n, n, 1});
    const std::size_t cells = field.cells();
    std::vector<float> eps(cells), ux(cells), uy(cells), uz(cells, 0.0f);
    const auto exact = [&](double r) { return omega * Ri * Ri * (Ro * Ro / r - r) / (Ro * Ro - Ri * Ri); };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::size_t i = field.index(x, y, 0);
            const double inner = insideCircle(x, y, c, c, Ri), outer = 1.0 - insideCircle(x, y, c, c, Ro);
            eps[i] = float(inner + outer);
            // The inner solid turns rigidly; the outer one rests.
            const double X = x + 0.5 - c, Y = y + 0.5 - c;
            ux[i] = float(inner > 0 ? -omega * Y : 0.0);
            uy[i] = float(inner > 0 ? omega * X : 0.0);
        }
    initialise<double>(field, [&](int x, int y, int) {
        const double X = x + 0.5 - c, Y = y + 0.5 - c, r = std::hypot(X, Y);
        const double u = r > Ri && r < Ro ? exact(r) / r : 0.0;
        return State{1.0, {-u * Y, u * X, 0.0}};
    });
    KernelParameters p;
    p.omega = 1.0 / tau;
    const std::vector<std::uint8_t> flags = markSolidInterior(eps, field.size());
    const SolidField solid = movingSolid(eps, ux, uy, uz, flags);
    const auto kernel = selectKernel<double>({"trt", false, true, false});
    const double nu = (tau - 0.5) / 3.0, gap = Ro - Ri;
    const long steps = long(gap * gap / nu); // one diffusion time across the gap
    for (long s = 0; s < steps; ++s) kernel(field, p, solid);
    double worst = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (eps[field.index(x, y, 0)] > 0) continue; // fluid cells only
            const double X = x + 0.5 - c, Y = y + 0.5 - c, r = std::hypot(X, Y);
            const State s = read(field, x, y, 0);
            const double uTheta = (-s.u[0] * Y + s.u[1] * X) / r;
            const double error = std::abs(uTheta - exact(r)) / tipSpeed;
            worst = std::isnan(error) ? INFINITY : std::max(worst, error); // a NaN must fail
        }
    std::printf("rotating inner cylinder, gap %.0f cells, tau %.2f, %ld steps: max |u_theta - exact| / (omega R_i) = "
                "%.3e\n",
                gap, tau, steps, worst);
    EXPECT_LT(worst, 0.02);

    // Torque on each cylinder (one cell long) from the cells it covers.
    std::vector<std::size_t> innerCells, outerCells;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::size_t i = field.index(x, y, 0);
            if (eps[i] <= 0) continue;
            (std::hypot(x + 0.5 - c, y + 0.5 - c) < 0.5 * (Ri + Ro) ? innerCells : outerCells).push_back(i);
        }
    const double exactTorque = 4 * M_PI * nu * omega * Ri * Ri * Ro * Ro / (Ro * Ro - Ri * Ri);
    const double inner = psmLoad(field, innerCells, solid, p, c, c).torqueZ;
    const double outer = psmLoad(field, outerCells, solid, p, c, c).torqueZ;
    std::printf("torque per unit length: inner %.5e, outer %.5e, exact -/+%.5e: errors %.2f %%, %.2f %%; "
                "inner + outer %.2e of exact\n",
                inner, outer, exactTorque, 100 * (-inner / exactTorque - 1), 100 * (outer / exactTorque - 1),
                (inner + outer) / exactTorque);
    // Bound: the PSM walls sit within a fraction of a cell of R_i and R_o (the profile's 1.2 %);
    // the torque goes with R_i² R_o²/(R_o² − R_i²): 3 %. Measured −1.24 % (inner), −1.25 % (outer).
    EXPECT_NEAR(-inner / exactTorque, 1.0, 0.03);
    EXPECT_NEAR(outer / exactTorque, 1.0, 0.03);
    // Steady state: what the fluid takes from the inner cylinder it gives to the outer one.
    // Measured −1.1e-5 of the exact torque; one cell less of margin gives −9.5e-5.
    EXPECT_LT(std::abs(inner + outer) / exactTorque, 3e-5);
}

namespace {

// What is left of a checkerboard of density (amplitude 1e-2) put into the first wholly covered
// layer of a moving solid's face after 400 steps at τ = 0.502, over the amplitude. Layers 4–7
// of an n × n × 8 periodic box are solid (5, 6 interior; 4, 7 beside the fluid of 0–3),
// sliding in x with a stored velocity, or (turning) flagged solidTurning, spinning about the
// box's centre line as the paddle's cells do.
template <class T>
double checkerboardLeft(int n, bool turning) {
    const int nz = 8;
    const double tau = 0.502, slide = 0.05, spin = 0.004;
    FlowField<T> field({n, n, nz});
    const std::size_t cells = field.cells();
    std::vector<float> eps(cells, 0.0f), ux(cells, 0.0f), uy(cells, 0.0f), uz(cells, 0.0f);
    for (int z = 4; z < nz; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                eps[field.index(x, y, z)] = 1.0f;
                ux[field.index(x, y, z)] = float(slide);
            }
    const double centre = 0.5 * n;
    const auto solidVelocity = [&](int x, int y) {
        return turning ? std::array<double, 2>{-spin * (y + 0.5 - centre), spin * (x + 0.5 - centre)}
                       : std::array<double, 2>{slide, 0.0};
    };
    const auto sign = [](int x, int y) { return (x + y) % 2 ? -1.0 : 1.0; };
    const double amplitude0 = 1e-2;
    initialise<T>(field, [&](int x, int y, int z) {
        const bool face = z == 4 || z == nz - 1, solid = z >= 4;
        const auto u = solidVelocity(x, y);
        return State{1.0 + (face ? amplitude0 * sign(x, y) : 0.0), {solid ? u[0] : 0.0, solid ? u[1] : 0.0, 0.0}};
    });
    KernelParameters p;
    p.omega = 1.0 / tau;
    std::vector<std::uint8_t> flags = markSolidInterior(eps, field.size());
    SolidField solid;
    if (turning) {
        for (std::size_t c = 0; c < cells; ++c)
            if (eps[c] > 0) flags[c] |= solidTurning;
        solid.fraction = eps.data();
        solid.flags = flags.data();
        solid.spin.omega = spin;
        solid.spin.axis[0] = solid.spin.axis[1] = centre;
    } else {
        solid = movingSolid(eps, ux, uy, uz, flags);
    }
    const auto kernel = selectKernel<T>({"trt", false, true, false});
    for (int s = 0; s < 400; ++s) kernel(field, p, solid);
    double a = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) a += sign(x, y) * read(field, x, y, 4).rho;
    return std::abs(a) / (n * n) / amplitude0;
}

} // namespace

// The first wholly covered layer of a moving solid's face (cells with ε = 1 beside partly covered
// or fluid ones, so not interior) holds Noble & Torczynski's bounced non-equilibrium part
// undamped unless it is relaxed (updateCell): a checkerboard of density there, the mode that
// drained the paddle's shaft face at 0.5 mm (docs/stability.md), must die out, not persist.
// Both ways a solid moves (stored velocity, turning flag), fp64 and fp32, and a row width (18)
// that leaves a part lane set at each row's end.
TEST(MovingSolidFace, CheckerboardInTheCoveredFaceLayerDecays) {
    for (const int n : {16, 18})
        for (const bool turning : {false, true}) {
            const double left64 = checkerboardLeft<double>(n, turning), left32 = checkerboardLeft<float>(n, turning);
            std::printf("checkerboard of density in the covered face layer of a %s solid, %d cells wide, tau 0.502: "
                        "%.2e (fp64), %.2e (fp32) of it left after 400 steps\n",
                        turning ? "turning" : "sliding", n, left64, left32);
            // Bound: measured 1.7e-6 left (sliding, fp64) with coveredRelaxation ½, 7.8e-7 with 1;
            // undamped (coveredRelaxation 0, the face as it was) 0.66 of it stays. fp32 holds ρ to
            // ~1e-7, a 1e-5 share of the amplitude.
            EXPECT_LT(left64, 1e-3);
            EXPECT_LT(left32, 1e-3);
        }
}
