// lbmThroughput: cells updated per second of the D3Q19 stream–collide kernel for each
// collision operator × precision, on 1 core and on all cores, set against the memory
// bandwidth measured in the same run, and on the USP vessel with the paddle turning against
// a periodic box of the same cells (the paddle overhead). Each figure is the median of 5 repetitions, each
// interleaved with a bandwidth measurement, over arrays of at least 4× the last-level cache.
#include "flow/SpinUp.h"
#include "flow/Throughput.h"
#include "flow/VesselFlow.h"
#include "lbm/Kernels.h"

#include <mpi.h>

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

using namespace tabletsim;
using namespace tabletsim::lbm;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Last-level cache from sysfs or sysconf; 0 when the system does not say.
std::size_t lastLevelCache() {
    std::size_t best = 0;
    for (int i = 0; i < 8; ++i) {
        std::ifstream f("/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(i) + "/size");
        std::string s;
        if (!(f >> s)) continue;
        std::size_t v = std::stoul(s);
        if (s.back() == 'K') v *= 1024;
        if (s.back() == 'M') v *= 1024 * 1024;
        best = std::max(best, v);
    }
    if (best == 0) {
        const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE), l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
        best = std::size_t(std::max({l3, l2, 0L}));
    }
    return best;
}

// In-place update of every element (one read and one write each, as an in-place LBM step
// does), and a STREAM copy; bytes counted as read + write, no write-allocate. On the same
// memory as the populations (PageArray: huge pages where the system gives them).
struct Bandwidth {
    PageArray<float> a, b;
    explicit Bandwidth(std::size_t bytes) : a(bytes / sizeof(float), 1.0f), b(bytes / sizeof(float), 0.0f) {}
    double inPlace() {
        const auto t0 = Clock::now();
        float* p = a.data();
        const std::size_t n = a.size();
#pragma omp parallel for simd schedule(static)
        for (std::size_t i = 0; i < n; ++i) p[i] = p[i] * 0.999f + 0.001f;
        return 2.0 * double(n) * sizeof(float) / seconds(t0, Clock::now());
    }
    double copy() {
        const auto t0 = Clock::now();
        const float* s = a.data();
        float* d = b.data();
        const std::size_t n = a.size();
#pragma omp parallel for simd schedule(static)
        for (std::size_t i = 0; i < n; ++i) d[i] = s[i];
        return 2.0 * double(n) * sizeof(float) / seconds(t0, Clock::now());
    }
};

struct Figure {
    double mlups, inPlace, copy;
};

template <class T>
Figure measure(const std::string& op, bool les, int n, int steps, int reps, Bandwidth& bw) {
    FlowField<T> field({n, n, n});
    // A gentle shear flow, so no cell sits at exact equilibrium.
    T f[D3Q19::q];
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const T u[3] = {T(0.05 * std::sin(6.283185307 * y / n)), T(0.02 * std::cos(6.283185307 * z / n)), T(0)};
                for (int i = 0; i < D3Q19::q; ++i) f[i] = Cell<T>::equilibrium(i, T(1), u);
                field.store(x, y, z, f);
            }
    KernelParameters p;
    p.omega = 1.0 / 0.5015;
    p.smagorinsky = les ? 0.14 : 0.0;
    const auto kernel = selectKernel<T>({op, les, false, false});
    kernel(field, p, {}); // warm-up: page faults, parity
    std::vector<double> rates, inPlace, copy;
    for (int r = 0; r < reps; ++r) {
        inPlace.push_back(bw.inPlace());
        const auto t0 = Clock::now();
        for (int s = 0; s < steps; ++s) kernel(field, p, {});
        rates.push_back(double(field.cells()) * steps / seconds(t0, Clock::now()) * 1e-6);
        copy.push_back(bw.copy());
    }
    return {median(rates), median(inPlace), median(copy)};
}

// The USP vessel at 50 rpm with the paddle turning (spinUpFlow's step: paddle placed in its
// annulus, torque, kernel, halo, free-slip surface), fp32 TRT + LES, at the dx that gives about
// `cells` cells; and a periodic box of the same cells without solids, for the paddle overhead.
struct VesselFigure {
    double mlups, fluidMlups, boxMlups, overhead, inPlace, cells, annulus;
    std::array<int, 3> n;
};

VesselFigure measureVessel(double cells, int steps, int reps, Bandwidth& bw) {
    flow::FlowSetup s;
    s.fluid.mediumName = "water37C";
    s.fluid.density = 993.3;
    s.fluid.kinematicViscosity = 6.97e-7;
    s.fluid.rpm = 50;
    s.fluid.latticeTipVelocity = 0.1;
    s.fluid.collision = "trt";
    s.fluid.magicParameter = 3.0 / 16.0;
    s.fluid.les = true;
    s.fluid.smagorinskyConstant = 0.14;
    // dx for the wanted cell count: the box is (D/dx + 2)² (h/dx + 2) cells.
    double dx = 1e-3;
    for (int k = 0; k < 50; ++k) {
        const auto v = flow::vesselLattice(s.dims, dx);
        dx *= std::cbrt(double(v.box.cells()) / cells);
    }
    s.fluid.dx = dx;
    s.units = latticeUnits(s.fluid, s.dims.vesselDiameter, 0.5 * s.dims.topChord);
    s.lattice = flow::vesselLattice(s.dims, dx);
    s.vessel = vesselMesh(s.dims);
    s.paddle = paddleMesh(s.dims);
    VesselFigure out{};
    out.n = s.lattice.box.n;
    out.cells = double(s.lattice.box.cells());
    const double liquid = s.dims.fillVolume / (dx * dx * dx);
    std::vector<double> rates, boxRates, overheads, inPlace;
    // The vessel and the box step in turns within each repetition, so that both see the same
    // machine (a shared host's bandwidth drifts between repetitions).
    auto vessel = flow::makeVesselFlow(s, MPI_COMM_WORLD);
    out.annulus = double(vessel->annulusCells());
    const double omega = flow::paddleOmega(s.fluid, 1.0);
    double angle = 0;
    vessel->step(angle, omega); // warm-up
    FlowField<float> box(s.lattice.box.n);
    KernelParameters p;
    p.omega = 1.0 / s.units.tau;
    p.smagorinsky = 0.14;
    const auto kernel = selectKernel<float>({"trt", true, false, false});
    kernel(box, p, {});
    for (int r = 0; r < reps; ++r) {
        inPlace.push_back(bw.inPlace());
        auto t0 = Clock::now();
        for (int k = 0; k < steps; ++k) {
            angle += omega * s.units.dt;
            vessel->step(angle, omega);
        }
        rates.push_back(out.cells * steps / seconds(t0, Clock::now()) * 1e-6);
        t0 = Clock::now();
        for (int k = 0; k < steps; ++k) kernel(box, p, {});
        boxRates.push_back(out.cells * steps / seconds(t0, Clock::now()) * 1e-6);
        overheads.push_back(boxRates.back() / rates.back() - 1);
    }
    out.mlups = median(rates);
    out.fluidMlups = out.mlups * liquid / out.cells;
    out.boxMlups = median(boxRates);
    // Of each repetition's pair (stepped back to back): the machine's drift between repetitions
    // cancels, which the ratio of the two medians does not do.
    out.overhead = median(overheads);
    out.inPlace = median(inPlace);
    return out;
}

} // namespace

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    bool quick = false, vesselOnly = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-quick")) {
            quick = true;
        } else if (!std::strcmp(argv[i], "-vessel")) {
            vesselOnly = true;
        } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
            std::printf(
                "Usage: lbmThroughput [-quick] [-vessel]\n\nMLUPS of the D3Q19 kernel per operator and precision on 1 and all "
                "cores,\nwith the memory bandwidth measured in the same run. -quick: a small box (cache-resident "
                "on\nlarge caches, so its fractions are not the bound), finishing in under 30 s. -vessel: the "
                "vessel\nand its box only (the paddle overhead; nothing stored for checkCase).\n");
            MPI_Finalize();
            return 0;
        } else {
            std::fprintf(stderr, "lbmThroughput: unknown option '%s' (valid: -quick, -vessel, -help)\n", argv[i]);
            MPI_Finalize();
            return 1;
        }
    }
    const std::size_t llc = lastLevelCache();
    const std::size_t assumed = llc ? llc : std::size_t(256) << 20;
    // fp32 box of at least 4× the last-level cache (76 bytes per cell).
    int n = quick ? 64 : int(std::ceil(std::cbrt(4.0 * double(assumed) / 76.0)));
    const int steps = quick ? 10 : 8, reps = quick ? 3 : 5;
    const std::size_t bwBytes =
        quick ? std::size_t(256) << 20 : std::max<std::size_t>(4 * assumed, std::size_t(64) << 20);
    std::printf("last-level cache: %s\n",
                llc ? (std::to_string(llc >> 20) + " MiB").c_str() : "not reported by this system; assuming 256 MiB");
    std::printf(
        "box %d^3 = %.3g cells (fp32 %.0f MiB, fp64 %.0f MiB); bandwidth array %.0f MiB; %d steps x %d repetitions%s\n",
        n, double(n) * n * n, 76.0 * n * n * n / 1048576, 152.0 * n * n * n / 1048576, double(bwBytes) / 1048576, steps,
        reps, quick ? " (-quick: not the bound)" : "");
    Bandwidth bw(bwBytes);
    const int cores = omp_get_max_threads();
    std::printf("\n%-12s %-5s %-7s %9s %12s %10s %9s %10s\n", "operator", "prec", "threads", "MLUPS", "in-place GB/s",
                "copy GB/s", "bound", "fraction");
    double result = 0, resultFraction = 0;
    flow::Throughput stored; // all cores, for checkCase's estimates
    for (int threads : {1, cores}) {
        if (vesselOnly) break;
        omp_set_num_threads(threads);
        for (const bool fp64 : {false, true})
            for (const auto& [op, les] : std::vector<std::pair<std::string, bool>>{
                     {"bgk", false}, {"trt", false}, {"regularized", false}, {"trt", true}}) {
                const Figure f =
                    fp64 ? measure<double>(op, les, n, steps, reps, bw) : measure<float>(op, les, n, steps, reps, bw);
                const double bytesPerCell = fp64 ? 304.0 : 152.0;
                const double bound = f.inPlace / bytesPerCell * 1e-6;
                std::printf("%-12s %-5s %-7d %9.1f %12.1f %10.1f %9.1f %9.1f%%\n", (op + (les ? "+les" : "")).c_str(),
                            fp64 ? "fp64" : "fp32", threads, f.mlups, f.inPlace * 1e-9, f.copy * 1e-9, bound,
                            100 * f.mlups / bound);
                std::fflush(stdout);
                if (threads == cores) stored.box[op + (les ? "+les" : "") + (fp64 ? " fp64" : " fp32")] = f.mlups;
                if (!fp64 && op == "trt" && les && threads == cores) {
                    result = f.mlups;
                    resultFraction = f.mlups / bound;
                }
            }
        if (cores == 1) break;
    }
    // The vessel: the same number of cells as the box above.
    std::printf("\nUSP vessel, 50 rpm, paddle turning, fp32 trt+les, about %d^3 cells (MLUPS over the bounding box;\n"
                "fluid: over the liquid's cells; box: a periodic box of the same cells, no solids; overhead: the median\n"
                "over repetitions of box / vessel rate - 1, each pair stepped back to back)\n",
                n);
    std::printf("%-7s %14s %9s %11s %11s %9s %10s %9s\n", "threads", "cells", "MLUPS", "fluid MLUPS", "box MLUPS",
                "overhead", "annulus", "fraction");
    double overhead = 0;
    for (int threads : {1, cores}) {
        omp_set_num_threads(threads);
        const VesselFigure v = measureVessel(double(n) * n * n, steps, reps, bw);
        const double bound = v.inPlace / 152.0 * 1e-6;
        char box[64];
        std::snprintf(box, sizeof box, "%dx%dx%d", v.n[0], v.n[1], v.n[2]);
        std::printf("%-7d %14s %9.1f %11.1f %11.1f %8.1f%% %10.0f %8.1f%%\n", threads, box, v.mlups, v.fluidMlups,
                    v.boxMlups, 100 * v.overhead, v.annulus, 100 * v.mlups / bound);
        std::fflush(stdout);
        if (threads == cores) {
            overhead = v.overhead;
            stored.vesselMlups = v.mlups;
        }
        if (cores == 1) break;
    }
    if (quick || vesselOnly) {
        std::printf("\n%s: not stored for checkCase (a full run stores its figures)\n", quick ? "-quick" : "-vessel");
    } else {
        const std::time_t now = std::time(nullptr);
        char date[32];
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
        stored.source = std::string("lbmThroughput ") + date;
        flow::writeThroughput(flow::measuredThroughputFile(), stored, flow::cpuModel(), cores);
        std::printf("\nstored for checkCase's run-time estimates: %s\n", flow::measuredThroughputFile().c_str());
    }
    if (vesselOnly)
        std::printf("RESULT paddle_overhead=%.3f\n", overhead);
    else
        std::printf("RESULT mlups=%.1f bandwidth_fraction=%.3f paddle_overhead=%.3f\n", result, resultFraction, overhead);
    MPI_Finalize();
    return 0;
}
