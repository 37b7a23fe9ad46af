#include "SphereBed.h"

#include "DragClosure.h"
#include "UnresolvedCoupling.h"
#include "core/Error.h"
#include "lbm/Kernels.h"
#include "lbm/MomentumExchange.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace tabletsim::coupling {

namespace {

// mt19937_64's sequence is fixed by the standard; the distributions are not, so map by hand: [0, 1).
double unitRandom(std::mt19937_64& random) { return double(random() >> 11) * 0x1.0p-53; }

// x in the periodic box [0, n).
double wrapped(double x, double n) { return x - n * std::floor(x / n); }

// The nearest image's separation a − b in a periodic box of side n, and its square length.
double separation(const std::array<double, 3>& a, const std::array<double, 3>& b, double n, double d[3]) {
    double r2 = 0;
    for (int k = 0; k < 3; ++k) {
        d[k] = a[k] - b[k];
        d[k] -= n * std::round(d[k] / n);
        r2 += d[k] * d[k];
    }
    return r2;
}

// Pushing apart leaves most spheres touching a neighbour; a random array (Beetstra et al.'s, a
// suspension's) is a hard-sphere fluid. Metropolis moves of hard spheres (a move is taken
// when it overlaps nothing), the step kept near 40 % acceptance, 200 moves a sphere.
std::vector<Particle> equilibrated(std::vector<Particle> bed, double n, std::mt19937_64& random) {
    const double contact = 2 * bed.front().radius;
    double step = 0.2 * contact;
    for (int sweep = 0; sweep < 200; ++sweep) {
        int taken = 0;
        for (std::size_t i = 0; i < bed.size(); ++i) {
            std::array<double, 3> c = bed[i].centre;
            for (auto& x : c) x = wrapped(x + step * (2 * unitRandom(random) - 1), n);
            bool free = true;
            for (std::size_t j = 0; j < bed.size() && free; ++j) {
                if (j == i) continue;
                double d[3];
                free = separation(c, bed[j].centre, n, d) >= contact * contact;
            }
            if (free) {
                bed[i].centre = c;
                ++taken;
            }
        }
        step *= double(taken) / bed.size() > 0.4 ? 1.1 : 0.9;
        step = std::min(step, 0.5 * n);
    }
    return bed;
}

} // namespace

std::vector<Particle> randomBed(double n, int count, double radius, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const auto uniform = [&] { return unitRandom(random) * n; };
    std::vector<Particle> bed(count);
    for (auto& q : bed) {
        q.centre = {uniform(), uniform(), uniform()};
        q.radius = radius;
    }
    const double contact = 2 * radius, tolerance = 1e-9 * radius;
    for (int sweep = 0; sweep < 20000; ++sweep) {
        double worst = 0;
        for (int i = 0; i < count; ++i)
            for (int j = i + 1; j < count; ++j) {
                double d[3];
                const double r2 = separation(bed[i].centre, bed[j].centre, n, d);
                if (r2 >= contact * contact) continue;
                const double r = std::max(std::sqrt(r2), 1e-12), overlap = contact - r;
                worst = std::max(worst, overlap);
                // Half the overlap each, a little more so that touching pairs part.
                const double push = 0.5 * overlap * (1 + 1e-6) / r;
                for (int a = 0; a < 3; ++a) {
                    bed[i].centre[a] = wrapped(bed[i].centre[a] + push * d[a], n);
                    bed[j].centre[a] = wrapped(bed[j].centre[a] - push * d[a], n);
                }
            }
        if (worst <= tolerance) return equilibrated(bed, n, random);
    }
    const double fraction = count * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3) / std::pow(double(n), 3);
    throw Error("randomBed: " + std::to_string(count) + " spheres at solid fraction " + std::to_string(fraction) +
                " still overlap after 20000 sweeps; take fewer spheres or a larger box");
}

namespace {

template <class T>
BedDrag run(int n, const std::vector<Particle>& spheres, const BedFlow& s, const std::vector<Body>& bodies) {
    lbm::FlowField<T> f({n, n, n});
    const double volume = double(n) * n * n, nu = (s.tau - 0.5) / 3;
    {
        const T u[3] = {T(s.startVelocity), T(0), T(0)};
        T eq[lbm::D3Q19::q];
        for (int i = 0; i < lbm::D3Q19::q; ++i) eq[i] = lbm::Cell<T>::equilibrium(i, T(1), u);
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) f.store(x, y, z, eq);
    }
    lbm::KernelParameters p;
    p.omega = 1.0 / s.tau;
    p.smagorinsky = s.smagorinsky;
    p.force[0] = s.bodyForce;
    const bool resolved = s.kernelHalfWidth <= 0;
    std::vector<float> fraction(f.cells(), 0.0f);
    std::vector<std::uint8_t> flags(f.cells(), 0);
    ParticleOverlay overlay(f.size(), {true, true, true});
    UnresolvedCoupling unresolved(f.size(), {true, true, true}, resolved ? 1.0 : s.kernelHalfWidth);
    lbm::SolidField solid;
    BedDrag r{};
    // What the body force puts into the lattice each step: Σ (1 − B) g (the kernel's share).
    double input = volume * p.force[0];
    if (resolved) {
        overlay.apply(spheres, fraction, flags, {}, bodies);
        solid.fraction = fraction.data();
        solid = overlay.solid(solid);
        r.solidFraction = overlay.coveredVolume() / volume;
        double liquid = 0;
        for (std::size_t k = 0; k < f.cells(); ++k)
            liquid += 1 - lbm::detail::solidWeight(double(fraction[k]), s.tau - 0.5, solid.weighting);
        input = liquid * p.force[0];
    } else {
        for (const auto& q : spheres) r.solidFraction += 4.0 / 3.0 * std::numbers::pi * std::pow(q.radius, 3);
        r.solidFraction /= volume;
    }
    const auto kernel = lbm::selectKernel<T>({"trt", s.smagorinsky > 0, resolved, true});
    // The drag the coming step exchanges, summed over the spheres.
    const auto drag = [&] {
        const auto loads = resolved ? overlay.loads(f, solid, p) : unresolved.loads(f, spheres, solid, p, nu);
        if (!resolved) unresolved.forceInto(p);
        double sum = 0;
        for (const auto& l : loads) sum += l.force[0];
        return sum;
    };
    double lastRatio = 0, lastJ = lbm::latticeMomentum(f)[0], dragSum = 0;
    constexpr long every = 200, most = 400000;
    for (r.steps = 1; r.steps <= most; ++r.steps) {
        const double F = drag();
        dragSum += F;
        kernel(f, p, solid);
        if (r.steps % every) continue;
        // The mean velocity with Guo's half force: the body force less, unresolved, the kernels'.
        const double F1 = drag(), J = lbm::latticeMomentum(f)[0];
        const double mean = (J + 0.5 * (input - (resolved ? 0.0 : F1))) / volume;
        r.superficial = resolved ? mean : mean * (1 - r.solidFraction);
        r.force = F1 / double(spheres.size());
        r.budget = (input - (J - lastJ) / every) / (dragSum / every);
        lastJ = J;
        dragSum = 0;
        const double ratio = r.force / r.superficial;
        if (std::abs(ratio - lastRatio) < 1e-5 * std::abs(ratio)) return r;
        lastRatio = ratio;
    }
    throw Error("bedDrag: the drag did not settle in " + std::to_string(most) + " steps (last F/U_s " +
                std::to_string(lastRatio) + ")");
}

} // namespace

BedDrag bedDrag(int n, const std::vector<Particle>& spheres, const BedFlow& flow, const std::vector<Body>& bodies) {
    if (!bodies.empty() && flow.kernelHalfWidth > 0) throw Error("bedDrag: bodies are resolved only");
    return flow.singlePrecision ? run<float>(n, spheres, flow, bodies) : run<double>(n, spheres, flow, bodies);
}

RandomArrayDrag randomArrayDrag(const RandomArrayCase& c) {
    const double cells = c.widths * c.diameter;
    const int n = int(std::lround(cells));
    if (std::abs(cells - n) > 1e-9) throw Error("randomArrayDrag: widths × diameter must be whole cells");
    const double sphere = std::numbers::pi / 6;
    const int count = std::max(1, int(std::lround(c.solidFraction * std::pow(c.widths, 3) / sphere)));
    std::vector<Particle> bed = randomBed(c.widths, count, 0.5, c.seed);
    for (auto& q : bed) {
        for (auto& x : q.centre) x *= c.diameter;
        q.radius *= c.diameter;
    }
    BedFlow flow = c.flow;
    const double nu = (flow.tau - 0.5) / 3, phi = count * sphere / std::pow(c.widths, 3);
    const double U = c.reynolds * nu / c.diameter, dragEach = 3 * std::numbers::pi * nu * c.diameter * U *
                                                              beetstraDrag(phi, c.reynolds);
    // Resolved, the body force acts on the liquid's share only; unresolved, on every cell.
    const double liquid = flow.kernelHalfWidth > 0 ? 1.0 : 1 - phi;
    flow.startVelocity = flow.kernelHalfWidth > 0 ? U / (1 - phi) : U;
    flow.bodyForce = count * dragEach / (std::pow(double(n), 3) * liquid);
    const BedDrag d = bedDrag(n, bed, flow);
    RandomArrayDrag r{};
    r.spheres = count;
    r.solidFraction = d.solidFraction;
    r.drag = d.force / (3 * std::numbers::pi * nu * c.diameter * d.superficial);
    r.reynolds = d.superficial * c.diameter / nu;
    r.beetstra = beetstraDrag(d.solidFraction, r.reynolds);
    r.budget = d.budget;
    r.steps = d.steps;
    return r;
}

} // namespace tabletsim::coupling
