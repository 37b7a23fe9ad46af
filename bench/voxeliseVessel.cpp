// Benchmark: voxelise the USP <711> Apparatus 2 vessel (and once the paddle) at 0.5 mm cells
// (-quick: 1 mm). Threads from OMP_NUM_THREADS. The last line is machine-readable:
//   RESULT cells=<n> seconds=<median of 3> threads=<k>
#include "geometry/UspGeometry.h"
#include "geometry/Voxelise.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

using namespace tabletsim;

namespace {

double secondsOf(const auto& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void usage(const char* program) {
    std::cout << "Usage: " << program << " [-quick] [-help]\n"
              << "  Voxelises the USP Apparatus 2 vessel at 0.5 mm cells (three times, median time)\n"
              << "  and the paddle once; threads from OMP_NUM_THREADS.\n"
              << "  -quick  1 mm cells\n"
              << "  -help   print this and exit\n";
}

} // namespace

int main(int argc, char** argv) {
    double dx = 0.5e-3;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "-quick")
            dx = 1e-3;
        else if (arg == "-help") {
            usage(argv[0]);
            return 0;
        } else {
            std::cerr << argv[0] << ": error: unknown option '" << arg << "'\n";
            usage(argv[0]);
            return 1;
        }
    }

    const UspDimensions dims; // USP nominal, as etc/geometry.yaml
    const TriangleMesh vessel = vesselMesh(dims);
    const TriangleMesh paddle = paddleMesh(dims);
    const double R = dims.vesselRadius();
    // Two cells of margin, the origin off the geometry by a non-round fraction of a cell.
    const int nxy = int(std::ceil(2 * R / dx)) + 4;
    const int nz = int(std::ceil(dims.vesselHeight / dx)) + 4;
    const LatticeBox box{{-R - 2 * dx + 0.37 * dx, -R - 2 * dx + 0.61 * dx, -2 * dx + 0.13 * dx}, dx, {nxy, nxy, nz}};
    const int threads = voxeliseThreads();
    std::printf("voxeliseVessel: dx = %g m, lattice %d x %d x %d = %zu cells, %d thread(s)\n", dx, nxy, nxy, nz,
                box.cells(), threads);
    std::printf("vessel mesh %zu triangles, paddle mesh %zu triangles\n", vessel.triangles.size(),
                paddle.triangles.size());

    std::vector<double> times;
    std::vector<float> fraction;
    for (int run = 0; run < 3; ++run) {
        times.push_back(secondsOf([&] { fraction = insideFraction(vessel, box); }));
        std::printf("run %d: %.3f s\n", run + 1, times.back());
    }
    std::sort(times.begin(), times.end());
    const double median = times[1];
    const double volume = std::accumulate(fraction.begin(), fraction.end(), 0.0) * dx * dx * dx;
    const double exact = liquidVolume(dims, dims.vesselHeight);
    std::printf("vessel volume %.6e m^3, analytic %.6e m^3, relative error %.2e\n", volume, exact, volume / exact - 1);
    const double paddleSeconds = secondsOf([&] { fraction = insideFraction(paddle, box); });
    std::printf("paddle: %.3f s (one run)\n", paddleSeconds);
    std::printf("median %.3f s, %.3e cells/s\n", median, double(box.cells()) / median);
    std::printf("RESULT cells=%zu seconds=%.4f threads=%d\n", box.cells(), median, threads);
    return 0;
}
