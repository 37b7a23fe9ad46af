#pragma once
// The liquid inside a PSM particle is carried with it (its cells relax to the solid's velocity),
// so the momentum exchange also charges the particle for accelerating that liquid: as if its
// density were ρ_s + ρ_f. This gives that inertia back, F += ρ_f V Δv/Δt and
// T += ρ_f (2/5) r² V Δω/Δt with the particle's change over the last coupling step (the
// rigid-body form of Uhlmann 2005's correction). Measured on ten Cate's E4 (St 4): without it
// the sphere still accelerated at the floor, 6 % below the measured speed.
#include "dem/Liggghts.h"

#include <array>
#include <vector>

namespace tabletsim::coupling {

class InnerInertia {
public:
    // Adds the correction to forces[i], torques[i] (SI) of particle i of p for the change of its
    // velocity and spin since the last call, Δt = dt apart; a particle seen for the first time
    // (by tag) gets none. With `resolved`, only particles with resolved[i] (the unresolved carry
    // no liquid inside).
    void correct(const dem::Particles& p, double fluidDensity, double dt, std::vector<std::array<double, 3>>& forces,
                 std::vector<std::array<double, 3>>& torques, const std::vector<bool>* resolved = nullptr);

private:
    std::vector<std::array<double, 6>> last_; // v, ω by tag at the previous call (NaN: none)
};

} // namespace tabletsim::coupling
