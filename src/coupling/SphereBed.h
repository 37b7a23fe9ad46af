#pragma once
// Fixed spheres in a periodic box with the liquid driven through by a uniform body force until
// their drag is steady — the verification cases of the coupling (docs/validation.md): the simple
// cubic array (SphereArray.h), random arrays against a drag correlation, and one bed coupled
// resolved (PSM spheres) and unresolved (drag kernels, UnresolvedCoupling.h) to compare the two.
// Lattice units: lengths in cells, velocities in cells per step, ρ_f = 1, flow along x.
#include "ParticleOverlay.h"

#include <cstdint>
#include <vector>

namespace tabletsim::coupling {

// `count` equal spheres of `radius` at random in a periodic cube of side `box`, none overlapping:
// uniform random centres pushed apart pair by pair (half the overlap each) until no two overlap
// by more than 1e-9 of a radius, then 200 hard-sphere Monte Carlo moves a sphere (an equilibrium
// hard-sphere fluid, as in Beetstra et al.'s arrays, below its freezing point at 0.49). The same
// seed gives the same bed on every machine.
std::vector<Particle> randomBed(double box, int count, double radius, std::uint64_t seed);

struct BedFlow {
    double tau = 0.6;            // τ₀
    double smagorinsky = 0;      // C_s; 0: no LES
    double bodyForce = 0;        // along x, per cell (resolved: on each cell's liquid share)
    double startVelocity = 0;    // the liquid's uniform velocity at the start (the expected one)
    double kernelHalfWidth = 0;  // 0: resolved (PSM spheres); else unresolved over this kernel
    bool singlePrecision = false;
};

struct BedDrag {
    double force;          // mean drag per sphere along x: momentum exchange (resolved) or closure
    double superficial;    // U_s along x (unresolved: the lattice's mean velocity × the bed's voidage,
                           // the lattice carrying none — the closure reads it as interstitial)
    double solidFraction;  // the spheres' volume over the box (resolved: as mapped on the cells)
    double budget;         // the spheres' drag by the lattice's books (force in − dJ/dt) over `force`
    long steps;
};

// Runs until force/superficial changes by less than 1e-5 of itself over 200 steps; throws
// Error when that takes more than 4e5 steps. The mean flow settles over the box's mass over the bed's drag coefficient; the
// ratio with the mean velocity of the moment is steady long before.
// Bodies: the shapes of spheres with body >= 0 (resolved only); `force` is then the total drag
// over spheres.size().
BedDrag bedDrag(int n, const std::vector<Particle>& spheres, const BedFlow& flow, const std::vector<Body>& bodies = {});

// A random array against Beetstra, van der Hoef & Kuipers (2007; DragClosure.h), whose fit to
// lattice-Boltzmann random arrays is the closure the unresolved coupling uses: the spheres of
// randomBed(widths, ·, 0.5, seed) — the same bed at every resolution — on a lattice of
// `diameter` cells per sphere diameter, driven by the body force that gives Re in the fit.
struct RandomArrayCase {
    double diameter = 12;        // cells per sphere diameter
    double widths = 4;           // the box's side in diameters (widths × diameter whole cells)
    double solidFraction = 0.2;  // aimed at; the count is the nearest whole number of spheres
    double reynolds = 1;         // U_s d / ν the body force is set for
    std::uint64_t seed = 1;
    BedFlow flow;                // tau, smagorinsky, kernelHalfWidth (unresolved), precision
};

struct RandomArrayDrag {
    int spheres;
    double solidFraction; // of the bed (resolved: as mapped)
    double drag;          // measured F / (3π μ d U_s)
    double beetstra;      // beetstraDrag at the bed's solid fraction and the reached Re
    double reynolds;      // U_s d / ν reached
    double budget;        // as BedDrag::budget
    long steps;
};
RandomArrayDrag randomArrayDrag(const RandomArrayCase& c);

} // namespace tabletsim::coupling
