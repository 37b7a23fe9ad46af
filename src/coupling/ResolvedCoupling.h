#pragma once
// One coupling step of resolved particles (DESIGN.md §4–5): LIGGGHTS' particles laid over the
// lattice's solid as PSM spheres (ParticleOverlay), the fluid's force and torque on each read
// from the populations the coming collision reads, the lattice stepped, and the loads handed to
// LIGGGHTS (FluidLoads), which applies them on every DEM sub-step of the coupling step: the
// impulse a particle receives over the step is what the fluid lost in it.
#include "FluidLoads.h"
#include "InnerInertia.h"
#include "ParticleOverlay.h"
#include "dem/Liggghts.h"
#include "lbm/Kernels.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace tabletsim::coupling {

// Where the lattice sits and what its units are: cell (0, 0, 0) spans [origin, origin + dx)³.
struct LatticeFrame {
    double dx = 1, dt = 1;       // m, s
    double density = 1;          // ρ_f (kg/m³) of lattice density 1
    std::array<double, 3> origin{0, 0, 0};
    double force() const;        // N per lattice force unit
    double torque() const { return force() * dx; }
};

class ResolvedCoupling {
public:
    ResolvedCoupling(const LatticeFrame& frame, std::array<int, 3> n, std::array<bool, 3> periodic);

    // LIGGGHTS' commands before its first run, and the hook after them (FluidLoads).
    static std::vector<std::string> commands() { return FluidLoads::commands(); }
    void attach(dem::Liggghts& lig, const std::array<double, 3>& gravity);

    // The inner liquid's inertia given back (InnerInertia; on by default).
    void setInternalInertia(bool on) { internalInertia_ = on; }

    // One coupling step: the particles now (gathered on every rank) over the base solid in
    // fraction/flags, `fluidStep(solid)` steps the lattice with the field it is given, then
    // LIGGGHTS runs demSteps steps under the loads.
    template <class T>
    void step(dem::Liggghts& lig, const lbm::FlowField<T>& f, std::vector<float>& fraction,
              std::vector<std::uint8_t>& flags, const lbm::SolidField& base, const lbm::KernelParameters& p,
              const std::function<void(const lbm::SolidField&)>& fluidStep, long long demSteps);

    // The particles of the last step (as gathered before it) and the fluid's loads on them (SI;
    // the exchange's, plus the inner liquid's inertia when that is on).
    const dem::Particles& particles() const { return particles_; }
    const std::vector<std::array<double, 3>>& forces() const { return forces_; }
    const std::vector<std::array<double, 3>>& torques() const { return torques_; }
    ParticleOverlay& overlay() { return overlay_; }

private:
    LatticeFrame frame_;
    ParticleOverlay overlay_;
    FluidLoads loads_;
    dem::Particles particles_;
    std::vector<std::array<double, 3>> forces_, torques_;
    bool internalInertia_ = true;
    InnerInertia inner_;
};

} // namespace tabletsim::coupling
