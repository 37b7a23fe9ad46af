// plateDrag: how well the moving PSM solid gives a blade's drag (issue 12) — a flat plate t cells
// thick and 6t high pushed broadside at U = 0.05 (lattice units) from rest through liquid at rest,
// in a periodic box of 24t × 16t cells (2D: one cell deep), TRT + Smagorinsky 0.14, fp32, at a
// fixed Reynolds number U·6t/ν = 1800: τ₀ − ½ = 1e-3 at t = 2 (the paddle's blade at 1 mm is
// 2 cells thick at τ₀ − ½ ≈ 1e-3), 4e-3 at 8. The drag coefficient C_d = F / (½ ρ U² · 6t),
// averaged while the plate travels from 4t to 12t (after the start, before its wake comes round),
// for t = 2, 3, 4, 6, 8 against t = 16 and 32 (the resolved reference), for each solid weighting
// and covered-cell relaxation (fluid.yaml psm). Results and the command: docs/validation.md.
//   plateDrag [-thickness LIST] [-variants default|all] [-precision fp32|fp64]
#include "lbm/Kernels.h"
#include "lbm/MomentumExchange.h"
#include "lbm/MovingSolid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace tabletsim::lbm;

namespace {

constexpr double speed = 0.05, reynolds = 1800, smagorinsky = 0.14;

// Overlap of [a, b) with the cell [i, i + 1).
double overlap(double a, double b, int i) { return std::max(0.0, std::min(b, i + 1.0) - std::max(a, double(i))); }

struct Result {
    double cd = 0, tauMinusHalf = 0, seconds = 0;
    bool finite = true;
};

template <class T>
Result run(int t, SolidWeighting weighting, double covered) {
    const int nx = 24 * t, ny = 16 * t;
    const double height = 6.0 * t, nu = speed * height / reynolds, tauMinusHalf = 3 * nu;
    FlowField<T> field({nx, ny, 1});
    const std::size_t cells = field.cells();
    std::vector<float> eps(cells), ux(cells), uy(cells, 0.0f), uz(cells, 0.0f);
    std::vector<std::uint8_t> flags(cells);
    std::vector<std::size_t> plate;
    KernelParameters p;
    p.omega = 1.0 / (0.5 + tauMinusHalf);
    p.smagorinsky = smagorinsky;
    const auto kernel = selectKernel<T>({"trt", true, true, false});
    SolidField solid = movingSolid(eps, ux, uy, uz, flags);
    solid.weighting = weighting;
    solid.coveredRelaxation = covered;
    const double y0 = 0.5 * (ny - height), x0 = 2.0 * t; // the plate's lower edge, its back at the start
    const long first = long(4.0 * t / speed), last = long(12.0 * t / speed);
    double sum = 0;
    long samples = 0;
    const auto start = std::chrono::steady_clock::now();
    for (long step = 0; step <= last; ++step) {
        const double back = x0 + speed * double(step);
        plate.clear();
        for (int y = 0; y < ny; ++y) {
            const double fy = overlap(y0, y0 + height, y);
            for (int x = 0; x < nx; ++x) {
                const std::size_t c = field.index(x, y, 0);
                eps[c] = float(fy * overlap(back, back + t, x));
                ux[c] = eps[c] > 0 ? float(speed) : 0.0f;
                if (eps[c] > 0) plate.push_back(c);
            }
        }
        flags = markSolidInterior(eps, {nx, ny, 1});
        solid.flags = flags.data(); // (a new array each step)
        if (step >= first) {
            sum += psmLoad(field, plate, solid, p, 0.0, 0.0).force[0];
            ++samples;
        }
        kernel(field, p, solid);
    }
    Result r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.tauMinusHalf = tauMinusHalf;
    r.cd = -sum / double(samples) / (0.5 * speed * speed * height); // the load on the plate is against U
    r.finite = std::isfinite(r.cd);
    return r;
}

std::vector<int> parseList(const char* text) {
    std::vector<int> v;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) v.push_back(std::atoi(item.c_str()));
    return v;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<int> thickness{2, 3, 4, 6, 8, 16, 32};
    bool all = false, fp64 = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-thickness") && i + 1 < argc) {
            thickness = parseList(argv[++i]);
        } else if (!std::strcmp(argv[i], "-variants") && i + 1 < argc) {
            const std::string v = argv[++i];
            if (v != "default" && v != "all") {
                std::fprintf(stderr, "plateDrag: -variants %s: valid are default, all\n", v.c_str());
                return 1;
            }
            all = v == "all";
        } else if (!std::strcmp(argv[i], "-precision") && i + 1 < argc) {
            const std::string v = argv[++i];
            if (v != "fp32" && v != "fp64") {
                std::fprintf(stderr, "plateDrag: -precision %s: valid are fp32, fp64\n", v.c_str());
                return 1;
            }
            fp64 = v == "fp64";
        } else if (!std::strcmp(argv[i], "-help")) {
            std::printf("Usage: plateDrag [-thickness 2,3,4,...] [-variants default|all] [-precision fp32|fp64]\n"
                        "A plate t cells thick pushed broadside through liquid at rest (Re 1800, TRT + Smagorinsky "
                        "0.14): its drag coefficient\nfor each t; -variants all: also each psm weighting and "
                        "covered relaxation 0.25, 1 (at t <= 8).\n");
            return 0;
        } else {
            std::fprintf(stderr, "plateDrag: unknown option '%s' (valid: -thickness LIST, -variants default|all, "
                                 "-precision fp32|fp64, -help)\n", argv[i]);
            return 1;
        }
    }
    struct Variant {
        const char* name;
        SolidWeighting weighting;
        double covered;
    };
    std::vector<Variant> variants{{"nobleTorczynski, covered 0.5 (default)", SolidWeighting::nobleTorczynski, 0.5}};
    if (all) {
        variants.push_back({"nobleTorczynski, covered 0.25", SolidWeighting::nobleTorczynski, 0.25});
        variants.push_back({"nobleTorczynski, covered 1", SolidWeighting::nobleTorczynski, 1.0});
        variants.push_back({"localTau, covered 0.5", SolidWeighting::localTau, 0.5});
        variants.push_back({"volumeFraction, covered 0.5", SolidWeighting::volumeFraction, 0.5});
    }
    std::printf("plate pushed broadside, Re %.0f, U = %.2f, TRT + Smagorinsky %.2f, %s; C_d over travel 4t..12t\n\n",
                reynolds, speed, smagorinsky, fp64 ? "fp64" : "fp32");
    std::printf("%-40s %4s %10s %9s %8s\n", "solid term", "t", "tau-1/2", "C_d", "wall s");
    for (const Variant& v : variants)
        for (const int t : thickness) {
            if (&v != &variants.front() && t > 8) continue; // the reference runs once, with the default
            const Result r = fp64 ? run<double>(t, v.weighting, v.covered) : run<float>(t, v.weighting, v.covered);
            std::printf("%-40s %4d %10.2e %9.4f %8.1f%s\n", v.name, t, r.tauMinusHalf, r.cd, r.seconds,
                        r.finite ? "" : "  (diverged)");
            std::fflush(stdout);
        }
    return 0;
}
