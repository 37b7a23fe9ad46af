// lbmStability: where each collision operator blows up as τ → ½, on an under-resolved 3D
// Taylor–Green vortex (the flow the USP vessel's cells see: cell Reynolds numbers far above
// one). For each operator × LES × τ − ½ × Ma it runs a fixed number of convective times and
// reports stable or the step of blow-up (NaN, or |u| above 1 in lattice units).
#include "lbm/Kernels.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace tabletsim::lbm;

namespace {

// Steps survived (== steps when stable) of a 3D Taylor–Green vortex, n³ cells, peak lattice
// velocity u0, for `convective` times n/u0.
long survived(const std::string& op, bool les, double tauMinusHalf, double u0, int n, double convective) {
    FlowField<float> field({n, n, n});
    const double k = 2 * 3.14159265358979 / n;
    float f[D3Q19::q];
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double X = k * (x + 0.5), Y = k * (y + 0.5), Z = k * (z + 0.5);
                const float u[3] = {float(u0 * std::sin(X) * std::cos(Y) * std::cos(Z)),
                                    float(-u0 * std::cos(X) * std::sin(Y) * std::cos(Z)), 0.0f};
                const double p = u0 * u0 / 16 * (std::cos(2 * X) + std::cos(2 * Y)) * (std::cos(2 * Z) + 2);
                for (int i = 0; i < D3Q19::q; ++i) f[i] = Cell<float>::equilibrium(i, float(1 + 3 * p), u);
                field.store(x, y, z, f);
            }
    KernelParameters params;
    params.omega = 1.0 / (0.5 + tauMinusHalf);
    params.smagorinsky = les ? 0.1 : 0.0;
    const auto kernel = selectKernel<float>({op, les, false, false});
    const long steps = long(convective * n / u0);
    for (long s = 1; s <= steps; ++s) {
        kernel(field, params, {});
        if (s % 50 == 0 || s == steps) {
            // A blown-up field has NaNs or velocities far above the sound speed.
            float worst = 0;
            for (int z = 0; z < n; z += 2)
                for (int y = 0; y < n; y += 2)
                    for (int x = 0; x < n; x += 2) {
                        Cell<float> c;
                        field.load(x, y, z, c.f);
                        const float F[3] = {0, 0, 0};
                        c.moments(F);
                        const float m = std::abs(c.u[0]) + std::abs(c.u[1]) + std::abs(c.u[2]);
                        if (!(m <= worst)) worst = m; // catches NaN
                    }
            if (!(worst < 1.0f)) return s;
        }
    }
    return steps;
}

} // namespace

int main(int argc, char** argv) {
    int n = 24;
    double convective = 10;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-quick")) {
            n = 16;
            convective = 5;
        } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
            std::printf("Usage: lbmStability [-quick]\n\nStability map of the collision operators (fp32) on an "
                        "under-resolved 3D Taylor-Green vortex:\noperator x LES x (tau - 1/2) x Ma. Default 24^3, 10 "
                        "convective times; -quick 16^3, 5.\n");
            return 0;
        } else {
            std::fprintf(stderr, "lbmStability: unknown option '%s' (valid: -quick, -help)\n", argv[i]);
            return 1;
        }
    }
    const std::vector<double> taus{1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5};
    // Lattice velocities 0.03, 0.06, 0.1 (DESIGN.md §4: 0.05–0.1 in use): Ma = u/c_s.
    const std::vector<double> machs{0.03 * std::sqrt(3.0), 0.06 * std::sqrt(3.0), 0.1 * std::sqrt(3.0)};
    std::printf("3D Taylor-Green, %d^3 cells, %.0f convective times (n/u0), fp32; S = stable, else the step of "
                "blow-up / steps\n\n",
                n, convective);
    std::printf("%-20s %-6s", "operator", "Ma");
    for (double t : taus) std::printf(" %9.0e", t);
    std::printf("   (tau - 1/2)\n");
    for (const auto& [op, les] : std::vector<std::pair<std::string, bool>>{{"bgk", false},
                                                                           {"trt", false},
                                                                           {"regularized", false},
                                                                           {"bgk", true},
                                                                           {"trt", true},
                                                                           {"regularized", true}})
        for (double ma : machs) {
            std::printf("%-20s %-6.3f", (op + (les ? "+les(0.1)" : "")).c_str(), ma);
            const double u0 = ma / std::sqrt(3.0);
            for (double t : taus) {
                const long total = long(convective * n / u0), s = survived(op, les, t, u0, n, convective);
                if (s == total)
                    std::printf(" %9s", "S");
                else
                    std::printf(" %8.0f%%", 100.0 * double(s) / double(total));
                std::fflush(stdout);
            }
            std::printf("\n");
        }
    return 0;
}
