#pragma once
// A bonded cluster of LIGGGHTS particles (an intact tablet) as the fluid sees it: one rigid body,
// mapped by ParticleOverlay as its envelope cylinder (not sphere by sphere, DESIGN.md §4), whose
// force and torque are shared out to its particles so that they add up to exactly that force and
// that torque about its centre of mass. The particles stay separate bodies to LIGGGHTS (the bonds
// hold them); what is rigid here is only the fluid's view: the body's motion is the members'
// centre-of-mass velocity and the spin of their angular momentum, and its orientation the best
// rotation of the members' positions at release onto their positions now (polar decomposition).
#include "ParticleOverlay.h"
#include "dem/Liggghts.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tabletsim::coupling {

class BondedBody {
public:
    // The members: the particles of `all` with member[i] non-zero, as they lie at release; the
    // envelope cylinder along `axis` (unit) read off their surfaces (dem::envelopeFromSurfaces).
    // Throws tabletsim::Error without members or with members in a line (no orientation).
    BondedBody(const dem::Particles& all, const std::vector<char>& member, std::array<double, 3> axis);

    // The body from the members' state in `all` (any order, by tag; every member present), in SI
    // units: centre of mass, its velocity and the spin L·I⁻¹ (members' own spins included), the
    // envelope where the best rotation since release puts it. gap: the largest member radius.
    Body motion(const dem::Particles& all);

    // Forces (N) on each particle of `all` (zero for non-members) that sum to `force` and whose
    // moments about the centre of mass sum to `torque` (point masses: F_i = m_i (F/M + α × r_i),
    // α = I⁻¹ T). Added to `forces` (indexed like `all`); uses the last motion()'s positions.
    void shareOut(const std::array<double, 3>& force, const std::array<double, 3>& torque, const dem::Particles& all,
                  std::vector<std::array<double, 3>>& forces) const;

    // The liquid inside the envelope moves with the body: the momentum exchange charges the body
    // for accelerating it. Gives it back as InnerInertia does for a sphere, ρ_f V ΔV/Δt and
    // ρ_f J Δω/Δt (J the envelope cylinder's inertia per density), for the change since the last
    // call Δt = dt apart (none at the first).
    void innerInertia(double fluidDensity, double dt, std::array<double, 3>& force, std::array<double, 3>& torque);

    std::size_t members() const { return tags_.size(); }
    bool isMember(std::int32_t tag) const;
    double mass() const { return mass_; }
    double envelopeRadius() const { return envelopeRadius_; }
    double envelopeHeight() const { return 2 * halfHeight_; }

private:
    std::vector<std::int32_t> tags_;               // sorted
    std::vector<double> massOf_;                   // per member, tags_ order
    std::vector<std::array<double, 3>> released_;  // members' positions from the centre of mass at release
    std::vector<std::array<double, 3>> now_;       // the same now (the last motion())
    std::array<double, 3> axis0_{}, midOffset0_{}; // the envelope's axis and mid-point from the centre at release
    double envelopeRadius_ = 0, halfHeight_ = 0, gap_ = 0, mass_ = 0;
    Body last_{};
    bool hasLast_ = false;
    std::array<double, 6> previous_{}; // V, Ω at the last innerInertia()
    bool hasPrevious_ = false;
};

} // namespace tabletsim::coupling
