#pragma once
// Particles as partially saturated cells of a lattice's solid field (DESIGN.md §4; Noble &
// Torczynski 1998): each particle's share of the cells it covers (SphereOverlap.h), the solid's
// velocity v + ω × r there, and the force and torque the fluid puts on each particle by momentum
// exchange. The particles lie over a base solid (walls, the turning paddle, walls sliding with a
// stored velocity) that the caller owns: apply() writes them into its fraction and flags, and
// into the velocities kept here, remove() puts the base back. Where solids
// share a cell their shares add (capped at 1) and the cell's solid velocity is the
// share-weighted mean; the cell's exchange is shared out by share, so the particles' forces and
// the base's sum to what the fluid loses. Lengths in cells, velocities in cells per step.
#include "lbm/FlowField.h"
#include "lbm/StreamCollide.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tabletsim::coupling {

struct Particle {
    std::array<double, 3> centre{};   // cell coordinates (cell x spans [x, x + 1))
    std::array<double, 3> velocity{}; // of the centre
    std::array<double, 3> spin{};     // angular velocity, rad per step
    double radius = 0;
    int body = -1; // the Body it belongs to (its shape, not its own sphere); -1: free
};

// A bonded cluster (an intact tablet) mapped as one impermeable body, not sphere by sphere: the
// pores of a dense packing mapped per sphere let liquid through at a rate set by τ and d/dx
// (DESIGN.md §4), a compact lets almost none. Cells whose centre lies half a cell inside the
// envelope cylinder and within `gap` of a member sphere's surface are wholly solid; the other
// cells its spheres touch take the union of their shares (Σ capped at 1). Every cell moves with
// the rigid body, v + ω × (x − centre). Lengths in cells, as for Particle.
struct Body {
    std::array<double, 3> centre{};   // of mass: velocity and torque refer to it
    std::array<double, 3> velocity{}; // cells per step
    std::array<double, 3> spin{};     // rad per step
    std::array<double, 3> envelopeCentre{}, axis{0, 0, 1}; // the envelope cylinder's mid-point and unit axis
    double envelopeRadius = 0, halfHeight = 0;
    double gap = 0; // how far past its spheres the solid may reach (closes the pores): the largest radius
};

// The fluid's force and torque (about the centre) on one particle, lattice units.
struct ParticleLoad {
    std::array<double, 3> force{}, torque{};
};

class ParticleOverlay {
public:
    // n: the lattice's box. periodic: per axis, whether a particle crossing the box's face
    // reappears at the other (a periodic test box); else cells outside the box are left out.
    ParticleOverlay(std::array<int, 3> n, std::array<bool, 3> periodic);

    // Lays `particles` over the base solid in fraction and flags (the kernel's SolidField arrays,
    // sized to the box); spin: the base's turning solid, for its cells flagged solidTurning.
    // Call remove() before the base changes (the paddle turns) and before the next apply().
    // Bodies: the shapes of particles with body >= 0 (indices into `bodies`).
    void apply(const std::vector<Particle>& particles, std::vector<float>& fraction,
               std::vector<std::uint8_t>& flags, const lbm::SolidField::Spin& spin,
               const std::vector<Body>& bodies = {});
    void remove(std::vector<float>& fraction, std::vector<std::uint8_t>& flags);

    // The base solid's stored velocity per cell, component a (zero: at rest; the turning cells
    // take the spin's instead). Set it while no particles are applied.
    std::vector<float>& baseVelocity(int a) { return velocity_[a]; }

    // The base field with the cells' stored velocities (the base's, and the particles' where they
    // are), for the kernel and for loads().
    lbm::SolidField solid(lbm::SolidField base) const;

    // Per particle (in apply()'s order), then per body (the torque about its centre; a body's
    // particles get nothing of their own): what the coming collision's solid term takes from the
    // cells it covers, read from the populations that collision reads (as lbm::psmLoad), so the
    // step that follows makes exactly this exchange. Only layers [p.zFirst, p.zEnd) count.
    template <class T>
    std::vector<ParticleLoad> loads(const lbm::FlowField<T>& f, const lbm::SolidField& solid,
                                    const lbm::KernelParameters& p) const;

    // The cells the particles cover (each once).
    const std::vector<std::size_t>& cells() const { return cells_; }
    // The particles' covered volume in cells (Σ of their shares, before any cap).
    double coveredVolume() const;

private:
    struct Cover {
        std::size_t slot;            // index into cells_
        int particle;                // or particles_ + body
        float share;                 // of the cell
        std::array<float, 3> offset; // cell centre − particle centre (unwrapped)
    };
    std::array<int, 3> n_;
    std::array<bool, 3> periodic_;
    std::size_t particles_ = 0, bodies_ = 0;
    std::vector<Cover> covers_;
    std::vector<std::size_t> cells_;
    std::vector<float> baseFraction_, total_; // per slot: the base's share, and base + particles
    std::vector<std::array<float, 3>> baseVelocity_; // per slot
    std::vector<std::uint8_t> baseFlags_;
    std::vector<std::int32_t> slotOf_; // per cell: its slot, −1 where no particle is
    std::vector<std::int32_t> bodyEntry_; // per cell: its entry in the body being mapped, −1 if none
    std::vector<float> velocity_[3];   // per cell: the solid's velocity (the base's, or the mix)
};

} // namespace tabletsim::coupling
