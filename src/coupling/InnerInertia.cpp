#include "InnerInertia.h"

#include <cmath>
#include <numbers>

namespace tabletsim::coupling {

void InnerInertia::correct(const dem::Particles& p, double fluidDensity, double dt,
                           std::vector<std::array<double, 3>>& forces, std::vector<std::array<double, 3>>& torques,
                           const std::vector<bool>* resolved) {
    const double nan = std::nan("");
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::size_t tag = std::size_t(p.tag[i]);
        if (tag >= last_.size()) last_.resize(tag + 1, {nan, nan, nan, nan, nan, nan});
        auto& last = last_[tag];
        const double r = p.radius[i], V = 4.0 / 3.0 * std::numbers::pi * r * r * r;
        const bool on = (!resolved || (*resolved)[i]) && !std::isnan(last[0]);
        const double inner = on ? fluidDensity * V / dt : 0.0;
        for (int a = 0; a < 3; ++a) {
            const double v = p.v[3 * i + a], w = p.omega[3 * i + a];
            if (inner > 0) {
                forces[i][a] += inner * (v - last[a]);
                torques[i][a] += 0.4 * r * r * inner * (w - last[3 + a]);
            }
            last[a] = v;
            last[3 + a] = w;
        }
    }
}

} // namespace tabletsim::coupling
