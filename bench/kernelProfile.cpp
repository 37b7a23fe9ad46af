// kernelProfile: the stream–collide kernel alone, one thread, for each operator × precision
// (and the PSM paths), with even and odd AA steps timed apart, in wall and thread CPU time.
// For A/B work on a shared machine: thread CPU time leaves out the time other processes held
// the core, and the even/odd split shows cache-set conflicts between the 19 population slots
// (even steps touch all 19 at the same offset; see docs/performance.md).
//
//   kernelProfile [NXxNYxNZ] [steps]        default 98x98x98, 10 steps
#include "lbm/Kernels.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

using namespace tabletsim::lbm;

namespace {

double threadSeconds() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// noSolid: the PSM kernel on ε = 0 everywhere, what the fluid of a vessel pays for the PSM path.
// circle: only the cells of the cylinder inscribed in the x–y rectangle (centred, the shorter side
// across) are updated (live row spans, as in the vessel), rates per updated cell.
template <class T>
void profile(const KernelChoice& choice, std::array<int, 3> n, int steps, bool noSolid = false, bool circle = false) {
    FlowField<T> field(n);
    T f[D3Q19::q];
    std::vector<float> eps(field.cells()), vel(field.cells());
    for (int z = 0; z < n[2]; ++z)
        for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
                const T u[3] = {T(0.05 * std::sin(6.283185307 * y / n[1])), T(0.02 * std::cos(6.283185307 * z / n[2])),
                                T(0.01 * std::sin(6.283185307 * x / n[0]))};
                for (int i = 0; i < D3Q19::q; ++i) f[i] = Cell<T>::equilibrium(i, T(1), u);
                field.store(x, y, z, f);
                eps[field.index(x, y, z)] = noSolid ? 0.0f : float(0.5 + 0.5 * std::sin(0.2 * x + 0.1 * y));
                vel[field.index(x, y, z)] = float(0.01 * std::cos(0.3 * z));
            }
    KernelParameters p;
    p.omega = 1.0 / 0.5015;
    p.smagorinsky = choice.les ? 0.14 : 0.0;
    if (choice.forced) p.force[0] = 1e-6;
    std::vector<RowSpan> rows;
    double live = double(field.cells());
    if (circle) {
        rows.resize(std::size_t(n[1]) * n[2]);
        live = 0;
        const double c = 0.5 * n[0], r2 = 0.25 * std::min(n[0], n[1]) * std::min(n[0], n[1]);
        for (int z = 0; z < n[2]; ++z)
            for (int y = 0; y < n[1]; ++y) {
                const double dy = y + 0.5 - 0.5 * n[1], h = r2 - dy * dy;
                RowSpan& s = rows[std::size_t(y) + std::size_t(n[1]) * z];
                if (h > 0) {
                    const int a = liveRowAlignment;
                    s.begin = std::max(0, int(std::floor((c - std::sqrt(h)) / a)) * a);
                    s.end = std::min(n[0], int(std::ceil((c + std::sqrt(h)) / a)) * a);
                }
                live += s.end - s.begin;
            }
        p.rows = rows.data();
    }
    SolidField solid;
    if (choice.psm) {
        solid.fraction = eps.data();
        solid.velocity[0] = solid.velocity[1] = vel.data();
    }
    const auto kernel = selectKernel<T>(choice);
    kernel(field, p, solid); // warm-up: page faults
    kernel(field, p, solid);
    double cpu[2] = {0, 0}, wall[2] = {0, 0};
    for (int s = 0; s < steps; ++s) {
        const int parity = field.oddNext() ? 1 : 0;
        const double c0 = threadSeconds(), w0 = wallSeconds();
        kernel(field, p, solid);
        cpu[parity] += threadSeconds() - c0;
        wall[parity] += wallSeconds() - w0;
    }
    const double cells = live * steps / 2 * 1e-6;
    std::string name = choice.collision + (choice.les ? "+les" : "") + (choice.psm ? " psm" : "") +
                       (choice.forced ? "+F" : "") + (noSolid ? " eps=0" : "") + (circle ? " circle" : "");
    std::printf("%-20s %-5s %10.1f %10.1f %10.1f %10.1f\n", name.c_str(), sizeof(T) == 4 ? "fp32" : "fp64",
                cells / cpu[0], cells / cpu[1], 2 * cells / (cpu[0] + cpu[1]), 2 * cells / (wall[0] + wall[1]));
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
    std::array<int, 3> n = {98, 98, 98};
    if (argc > 1 && std::sscanf(argv[1], "%dx%dx%d", &n[0], &n[1], &n[2]) != 3) {
        std::fprintf(stderr, "usage: kernelProfile [NXxNYxNZ] [steps]\n");
        return 1;
    }
    const int steps = argc > 2 ? std::max(2, std::atoi(argv[2])) & ~1 : 10;
    omp_set_num_threads(1);
    const std::size_t cells = std::size_t(n[0]) * n[1] * n[2];
    std::printf("box %dx%dx%d, %d steps, 1 thread; slot stride %% 4 KiB: fp32 %zu B, fp64 %zu B (0 would put the 19 "
                "slots in one cache set)\n",
                n[0], n[1], n[2], steps, FlowField<float>::slotStride(cells) * 4 % 4096,
                FlowField<double>::slotStride(cells) * 8 % 4096);
    std::printf("%-20s %-5s %10s %10s %10s %10s   (MLUPS)\n", "kernel", "prec", "even cpu", "odd cpu", "cpu", "wall");
    const std::vector<KernelChoice> choices = {{"bgk", false, false, false},        {"trt", false, false, false},
                                               {"regularized", false, false, false}, {"trt", true, false, false},
                                               {"regularized", true, true, false},   {"trt", true, true, false},
                                               {"trt", false, true, true}};
    for (const bool fp64 : {false, true})
    {
        for (const auto& c : choices) fp64 ? profile<double>(c, n, steps) : profile<float>(c, n, steps);
        const KernelChoice psm{"trt", true, true, false};
        fp64 ? profile<double>(psm, n, steps, true) : profile<float>(psm, n, steps, true);
        fp64 ? profile<double>(psm, n, steps, true, true) : profile<float>(psm, n, steps, true, true);
    }
    return 0;
}
