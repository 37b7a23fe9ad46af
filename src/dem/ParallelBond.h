#pragma once
// The parallel bond of Potyondy & Cundall (2004, Int. J. Rock Mech. Min. Sci. 41:1329): a disc
// of elastic material of radius R between two spheres, carrying a normal force, a shear force
// and bending and twisting moments, that breaks for good when the largest tensile or shear
// stress on its rim passes its strength. The normal force comes from the change of the
// centre distance since formation (no drift); shear force and moments are built up step by
// step from the relative motion (P&C eqs. 6–9) and kept perpendicular to, or along, the
// current bond axis.
#include <array>
#include <cstdint>

namespace tabletsim::dem {

using Vector = std::array<double, 3>;

struct ParallelBond {
    std::int32_t tagI = 0, tagJ = 0; // LIGGGHTS tags, tagI < tagJ
    std::int32_t pair = 0;           // index into BondSettings::pairs
    // At formation: bond radius, the two sphere radii, and the centre distance.
    double radius0 = 0, radiusI0 = 0, radiusJ0 = 0, length0 = 0;
    double normalStiffness = 0, shearStiffness = 0; // per area, Pa/m
    double tensileStrength = 0, shearStrength = 0;  // Pa, dry
    // History, all acting on particle I (J gets the opposite).
    Vector shearForce{};    // N, perpendicular to the axis
    Vector bendingMoment{}; // N·m, perpendicular to the axis
    double twistingMoment = 0; // N·m, about the axis (from I to J)
    double brokenAt = -1;   // s; negative while intact
    // How it broke: the stress past its strength, and which part of it was the larger.
    enum Failure : std::int32_t { none = 0, tensionByPull = 1, tensionByBending = 2, shearBySliding = 3, shearByTwist = 4 };
    std::int32_t failure = none;
    bool intact() const { return brokenAt < 0; }
};

// What one bond does to its two particles this step (zero for a broken bond).
struct BondLoad {
    Vector forceOnI{};   // N (J gets −forceOnI)
    Vector torqueOnI{}, torqueOnJ{}; // N·m
    double tensileStress = 0, shearStress = 0; // Pa, the largest on the bond's rim
    double pullStress = 0, bendingStress = 0, slidingStress = 0, twistStress = 0; // Pa, their parts
    bool broke = false;  // broke in this evaluation
};

struct BondBody {
    Vector x, v, omega;
    double radius = 0, mass = 0;
};

// The bond's radius now: shrinks with the smaller of its partners (a dissolving particle
// leaves less contact area).
double bondRadius(const ParallelBond& b, double radiusI, double radiusJ);

// Evaluates the bond between bodies I and J. With `dt` > 0 the shear force and moments first
// take this step's increment from the relative velocities (velocity-Verlet half-step values,
// so the increment equals the displacement over the step); dt = 0 re-evaluates the same step.
// `strengthFactor` (0..1] scales both strengths (wetting). `time` is recorded when it breaks.
// `dampingRatio` adds dashpots to the normal, shear, bending and twisting springs (not counted in
// the stresses).
// `momentContribution` (Potyondy 2015's moment-contribution factor, 0..1) scales the moments'
// share of the rim stresses that decide failure (not the moments themselves).
BondLoad evaluate(ParallelBond& b, const BondBody& i, const BondBody& j, double dt, double strengthFactor,
                  double dampingRatio, double time, double momentContribution = 1.0);

} // namespace tabletsim::dem
