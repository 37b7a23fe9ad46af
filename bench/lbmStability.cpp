// lbmStability: where each collision operator blows up as τ → ½, on an under-resolved 3D
// Taylor–Green vortex (the flow the USP vessel's cells see: cell Reynolds numbers far above
// one). For each operator × LES × τ − ½ × Ma it runs a fixed number of convective times and
// reports stable or the share of the run survived (NaN, or |u| above 1 in lattice units).
// -vessel: the same map in the USP vessel itself (PSM walls, free-slip surface, the paddle
// turning from rest), the viscosity set to give each τ − ½ at each Ma. The LES rows use the
// Smagorinsky constant etc/stabilityMap.yaml accepts (docs/stability.md).
#include "core/Case.h"
#include "flow/SpinUp.h"
#include "flow/VesselFlow.h"
#include "lbm/Kernels.h"
#include "lbm/StabilityMap.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace tabletsim;
using namespace tabletsim::lbm;

namespace {

// Share of the run survived (1 when stable) of a 3D Taylor–Green vortex, n³ cells, peak
// lattice velocity u0, for `convective` times n/u0, with Smagorinsky constant cs (0: no LES).
double taylorGreenSurvived(const std::string& op, double cs, double tauMinusHalf, double u0, int n, double convective) {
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
    params.smagorinsky = cs;
    const auto kernel = selectKernel<float>({op, cs > 0, false, false});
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
            if (!(worst < 1.0f)) return double(s) / double(steps);
        }
    }
    return 1.0;
}

// A point of the map: the share of the run survived (1 when stable) and what the run reached.
struct Point {
    double survived = 1;
    std::string reached; // empty: nothing to add
};

// A point in the vessel at cell size dx: blown up when the volume-mean kinetic energy is not
// finite, the mean lattice speed passes 0.3 (the tip moves at u_lat) or a cell's density leaves
// ρ₀ by more than 20 % (spinUpFlow's watch). Reached: the last revolution's mean kinetic energy
// (a paddle that drives little flow proves little) and the largest |ρ/ρ₀ − 1| sampled.
Point vesselPoint(const std::string& op, double cs, double tauMinusHalf, double uLat, double dx, double revolutions) {
    flow::FlowSetup s;
    s.fluid.mediumName = "stability";
    s.fluid.density = 1000;
    s.fluid.rpm = 50;
    s.fluid.dx = dx;
    s.fluid.latticeTipVelocity = uLat;
    s.fluid.collision = op;
    s.fluid.magicParameter = 3.0 / 16.0;
    s.fluid.les = cs > 0;
    s.fluid.smagorinskyConstant = cs;
    // τ − ½ = 3 ν u_lat / (U_tip dx): the viscosity that gives the wanted value.
    const double tip = 2 * 3.14159265358979 * s.fluid.rpm / 60 * 0.5 * s.dims.topChord;
    s.fluid.kinematicViscosity = tauMinusHalf * tip * dx / (3 * uLat);
    s.units = latticeUnits(s.fluid, s.dims.vesselDiameter, 0.5 * s.dims.topChord);
    s.lattice = flow::vesselLattice(s.dims, dx);
    s.vessel = vesselMesh(s.dims);
    s.paddle = paddleMesh(s.dims);
    auto vessel = flow::makeVesselFlow(s, MPI_COMM_WORLD);
    const double omega = flow::paddleOmega(s.fluid, 1.0), toLattice = s.units.dt / dx;
    const long steps = long(revolutions * s.units.stepsPerRevolution);
    const long lastRevolution = std::max(1L, steps - long(s.units.stepsPerRevolution));
    double angle = 0, lastKe = 0, worstDensity = 0;
    int lastSamples = 0;
    for (long k = 1; k <= steps; ++k) {
        vessel->step(angle, omega);
        angle += omega * s.units.dt;
        if (k % 50 == 0 || k == steps) {
            const flow::FlowMeans m = vessel->means();
            const double ke = m.kineticEnergy * toLattice * toLattice;
            worstDensity = std::max(worstDensity, std::abs(m.extremeDensity - 1));
            if (!(std::sqrt(2 * ke) < 0.3) || !(std::abs(m.extremeDensity - 1) <= 0.2))
                return {double(k) / double(steps), {}};
            if (k > lastRevolution) {
                lastKe += m.kineticEnergy;
                ++lastSamples;
            }
        }
    }
    char reached[128];
    std::snprintf(reached, sizeof reached, "last revolution's mean kinetic energy %.3g m2/s2, |rho/rho0 - 1| <= %.3f",
                  lastKe / std::max(1, lastSamples), worstDensity);
    return {1.0, reached};
}

struct Options {
    bool vessel = false, quick = false;
    int size = 24;          // Taylor–Green cells a side
    double convective = 10; // Taylor–Green run length in n/u0
    double dx = 4e-3, revolutions = 0;
    double smagorinsky = 0; // the LES rows' C_s (0: the map's accepted constant)
    std::string smagorinskySource;
    std::string only;                      // one operator; empty: all
    bool plainRows = true, lesRows = true; // -noLes, -les
    std::vector<double> taus, velocities;  // empty: the defaults
    bool stopAtFailure = false;
};

const char* validOptions = "-quick, -size N, -convective T, -smagorinsky C, -les, -noLes, -operator NAME, -tau LIST, "
                           "-latticeVelocity LIST, -stopAtFailure, -vessel, -dx M, -revolutions R, -help";

[[noreturn]] void usageError(const std::string& what) {
    std::fprintf(stderr, "lbmStability: %s (valid options: %s)\n", what.c_str(), validOptions);
    std::exit(1);
}

double positiveNumber(const char* option, const char* text) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end || !(v > 0) || !std::isfinite(v))
        usageError(std::string(option) + " wants a positive number, not '" + text + "'");
    return v;
}

// "1e-3,3e-4": the numbers of a comma-separated list.
std::vector<double> positiveNumbers(const char* option, const char* text) {
    std::vector<double> values;
    std::string item;
    for (const char* p = text;; ++p) {
        if (*p == ',' || !*p) {
            values.push_back(positiveNumber(option, item.c_str()));
            item.clear();
            if (!*p) break;
        } else {
            item += *p;
        }
    }
    return values;
}

// The constant the map counts LES from (etc/stabilityMap.yaml), 0.14 where it cannot be read.
void mapSmagorinsky(Options& o) {
    try {
        o.smagorinsky = readStabilityMap(Dict::read(etcDir() / "stabilityMap.yaml")).lesSmagorinsky;
        o.smagorinskySource = "the constant etc/stabilityMap.yaml accepts";
    } catch (const std::exception& e) {
        o.smagorinsky = 0.14;
        o.smagorinskySource = std::string("etc/stabilityMap.yaml unread (") + e.what() + "): 0.14";
    }
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        const auto value = [&]() -> const char* {
            if (i + 1 >= argc) usageError(std::string(a) + " wants a value");
            return argv[++i];
        };
        if (!std::strcmp(a, "-quick")) {
            o.quick = true;
            o.size = 16;
            o.convective = 5;
        } else if (!std::strcmp(a, "-size")) {
            o.size = int(positiveNumber(a, value()));
            if (o.size < 4 || o.size % 2) usageError("-size wants an even number of cells, 4 or more");
        } else if (!std::strcmp(a, "-convective")) {
            o.convective = positiveNumber(a, value());
        } else if (!std::strcmp(a, "-smagorinsky")) {
            o.smagorinsky = positiveNumber(a, value());
            o.smagorinskySource = "-smagorinsky";
        } else if (!std::strcmp(a, "-les")) {
            o.plainRows = false;
        } else if (!std::strcmp(a, "-noLes")) {
            o.lesRows = false;
        } else if (!std::strcmp(a, "-operator")) {
            o.only = value();
            const auto& known = collisionModels();
            if (std::find(known.begin(), known.end(), o.only) == known.end()) {
                std::string names;
                for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
                usageError("-operator '" + o.only + "' is not an operator (known: " + names + ")");
            }
        } else if (!std::strcmp(a, "-tau")) {
            o.taus = positiveNumbers(a, value());
        } else if (!std::strcmp(a, "-latticeVelocity")) {
            o.velocities = positiveNumbers(a, value());
        } else if (!std::strcmp(a, "-stopAtFailure")) {
            o.stopAtFailure = true;
        } else if (!std::strcmp(a, "-vessel")) {
            o.vessel = true;
        } else if (!std::strcmp(a, "-dx")) {
            o.dx = positiveNumber(a, value());
        } else if (!std::strcmp(a, "-revolutions")) {
            o.revolutions = positiveNumber(a, value());
        } else if (!std::strcmp(a, "-help") || !std::strcmp(a, "--help")) {
            std::printf(
                "Usage: lbmStability [options]\n\nStability map of the collision operators (fp32): operator x LES x "
                "(tau - 1/2) x Ma, on an\nunder-resolved 3D Taylor-Green vortex or (-vessel) in the USP vessel with "
                "the paddle turning.\n\n"
                "  -size N               Taylor-Green cells a side (default 24; -quick 16)\n"
                "  -convective T         Taylor-Green run length in convective times n/u0 (default 10; -quick 5)\n"
                "  -smagorinsky C        the LES rows' constant (default: the one etc/stabilityMap.yaml accepts)\n"
                "  -les, -noLes          only the rows with, or without, Smagorinsky LES\n"
                "  -operator NAME        only that collision operator\n"
                "  -tau LIST             the tau - 1/2 values, e.g. 1e-3,3e-4 (default 1e-1 ... 1e-5)\n"
                "  -latticeVelocity LIST peak (tip) lattice velocities, Ma = u/c_s (default 0.03,0.06,0.1; "
                "vessel 0.05,0.1)\n"
                "  -stopAtFailure        walk tau - 1/2 downwards and stop a row at its first failure ('-': not "
                "run)\n"
                "  -vessel               the USP vessel, 50 rpm from rest, cells of -dx M (default 0.004),\n"
                "                        -revolutions R per point (default 2; -quick 1)\n");
            std::exit(0);
        } else {
            usageError(std::string("unknown option '") + a + "'");
        }
    }
    if (!o.plainRows && !o.lesRows) usageError("-les and -noLes leave no rows");
    if (o.smagorinsky <= 0) mapSmagorinsky(o);
    if (o.taus.empty())
        o.taus = o.vessel ? std::vector<double>{1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5}
                          : std::vector<double>{1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5};
    // Lattice velocities (DESIGN.md §4: 0.05–0.1 in use).
    if (o.velocities.empty())
        o.velocities = o.vessel ? std::vector<double>{0.05, 0.1} : std::vector<double>{0.03, 0.06, 0.1};
    if (o.revolutions <= 0) o.revolutions = o.quick ? 1.0 : 2.0;
    if (o.stopAtFailure) std::sort(o.taus.begin(), o.taus.end(), std::greater<>());
    return o;
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The table: one row per operator × LES × lattice velocity, one column per τ − ½, each point
// from `run` (operator, C_s, τ − ½, u); what the stable points reached follows its row.
void printMap(const Options& o, const std::function<Point(const std::string&, double, double, double)>& run) {
    char les[32];
    std::snprintf(les, sizeof les, "+les(%.3g)", o.smagorinsky);
    std::printf("%-22s %-6s", "operator", "Ma");
    for (double t : o.taus) std::printf(" %9.3g", t);
    std::printf("   (tau - 1/2)  wall s\n");
    const Clock::time_point start = Clock::now();
    for (const bool withLes : {false, true}) {
        if (withLes ? !o.lesRows : !o.plainRows) continue;
        for (const auto& op : collisionModels()) {
            if (!o.only.empty() && op != o.only) continue;
            for (double u : o.velocities) {
                const Clock::time_point t0 = Clock::now();
                std::printf("%-22s %-6.3f", (op + (withLes ? les : "")).c_str(), u * std::sqrt(3.0));
                std::fflush(stdout);
                bool failed = false;
                std::string notes;
                for (double t : o.taus) {
                    if (failed && o.stopAtFailure) {
                        std::printf(" %9s", "-");
                        continue;
                    }
                    const Point p = run(op, withLes ? o.smagorinsky : 0.0, t, u);
                    failed |= p.survived < 1.0;
                    if (p.survived >= 1.0)
                        std::printf(" %9s", "S");
                    else
                        std::printf(" %8.0f%%", 100 * p.survived);
                    std::fflush(stdout);
                    char at[32];
                    std::snprintf(at, sizeof at, "    %.3g: ", t);
                    if (!p.reached.empty()) notes += at + p.reached + "\n";
                }
                std::printf("   %13.0f\n%s", secondsSince(t0), notes.c_str());
            }
        }
    }
    std::printf("\nwall time %.0f s\nEnd\n", secondsSince(start));
}

} // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv); // before MPI: a usage error exits at once
    MPI_Init(&argc, &argv);
    struct Finalize {
        ~Finalize() { MPI_Finalize(); }
    } finalize;
    if (o.vessel) {
        std::printf("USP vessel, dx = %.3g mm, paddle at 50 rpm from rest, %.3g revolutions, fp32, LES rows with "
                    "Smagorinsky %.3g (%s); S = stable, else the share survived\n\n",
                    o.dx * 1e3, o.revolutions, o.smagorinsky, o.smagorinskySource.c_str());
        printMap(o, [&](const std::string& op, double cs, double t, double u) {
            return vesselPoint(op, cs, t, u, o.dx, o.revolutions);
        });
    } else {
        std::printf("3D Taylor-Green, %d^3 cells, %.3g convective times (n/u0), fp32, LES rows with Smagorinsky %.3g "
                    "(%s); S = stable, else the share survived\n\n",
                    o.size, o.convective, o.smagorinsky, o.smagorinskySource.c_str());
        printMap(o, [&](const std::string& op, double cs, double t, double u) {
            return Point{taylorGreenSurvived(op, cs, t, u, o.size, o.convective), {}};
        });
    }
    return 0;
}
