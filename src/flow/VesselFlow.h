#pragma once
// The flow in the USP Apparatus 2 vessel: D3Q19 lattice over the vessel (VesselLattice), walls
// as PSM solid fractions of its STL, a free-slip liquid surface, the paddle turning as a PSM
// solid (RotatingPaddle), split into z slabs over the ranks of a communicator (lbm/Halo.h).
// spinUpFlow drives it from rest; dissolveTablet will continue it.
#include "coupling/ParticleOverlay.h"
#include "VesselLattice.h"
#include "geometry/Stl.h"
#include "geometry/UspGeometry.h"
#include "lbm/FluidSettings.h"

#include <mpi.h>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tabletsim::flow {

struct FlowSetup {
    UspDimensions dims;
    lbm::FluidSettings fluid;
    lbm::LatticeUnits units;
    VesselLattice lattice;
    TriangleMesh vessel; // the liquid space (closed, normals out of the liquid)
    TriangleMesh paddle; // blade and shaft at angle 0, axis x = y = 0
    // dt kept from the lattice a continued run started on (the rpm changed there), not the one
    // fluid.yaml's latticeTipVelocity gives: written to time.yaml, so the next continuation
    // keeps it too.
    bool keptTimeStep = false;
};

// Velocity (m/s) and pressure above the initial one (Pa) in one cell.
struct FlowSample {
    std::array<double, 3> U{0, 0, 0};
    double p = 0;
};

// Torques on the liquid (N·m about the shaft, +z), from what reaches its cells in one step: the
// paddle's (its partly covered cells' solid term and the links from its wholly covered cells),
// the vessel wall's, and the solid layer's above the free surface (through the free-slip pass).
struct LiquidTorques {
    double paddle = 0, wall = 0, surface = 0;
};

// The liquid's kinetic-energy books of one step (W): the power the paddle puts in (its torque
// times ω, as the solid term exchanges it), what the solid terms of paddle and wall dissipate,
// and the viscous and eddy dissipation 2ρν S:S (lbm::viscousDissipation, both ways).
struct LiquidPower {
    double input = 0, solidTerm = 0;
    double viscous = 0, viscousFromStress = 0; // by the strain of the velocities; by Π^neq
};

// A resolved particle as the flow sees it (SI, the vessel's frame: axis x = y = 0, z up from
// the vessel's lowest point), and the fluid's load on it.
struct FlowParticle {
    std::array<double, 3> centre{0, 0, 0}, velocity{0, 0, 0}, spin{0, 0, 0}; // m, m/s, rad/s
    double radius = 0;                                                        // m
    bool resolved = true; // a PSM sphere; else unresolved (drag closure, coupling/UnresolvedCoupling)
    int body = -1;        // resolved as part of that body (setParticles' bodies), not as its own sphere
};
// A bonded cluster mapped as one body (coupling::Body's fields in m, m/s and rad/s).
using FlowBody = coupling::Body;
struct FlowParticleLoad {
    std::array<double, 3> force{0, 0, 0}, torque{0, 0, 0}; // N, N·m about its centre
};

// Volume means over the liquid (cells weighted by 1 − ε).
struct FlowMeans {
    double kineticEnergy = 0; // ½|U|², m²/s²
    double liquidVolume = 0;  // m³ (Σ (1 − ε) dx³)
    // Lattice mass Σρ over every cell of the layers below the free surface, walls' too: what
    // streaming, collisions (the solid term included), the free-slip pass and the skipped cells'
    // bounce-back keep exactly (the solid layer above the surface buffers the free-slip pass).
    double mass = 0;
    // The lattice density ρ/ρ₀ furthest from 1 in any cell, where (m) and the cell's ε: the
    // weakly compressible flow the LBM models needs |ρ/ρ₀ − 1| ≪ 1 (spinUpFlow watches it).
    double extremeDensity = 1;
    std::array<double, 3> extremeAt{0, 0, 0};
    double extremeSolidFraction = 0;
};

class VesselFlow {
public:
    virtual ~VesselFlow() = default;
    // One lattice step with the paddle at `angle` (rad) turning at `omega` (rad/s). With
    // measureTorque, the momentum this step's collision exchanges between the paddle's cells and
    // the fluid (lbm/MomentumExchange.h) is summed first, from the populations it reads and the
    // paddle where it is now placed (the blade's leading cells carry most of it: measured after
    // the step, with the old placement, it came out 6× lower).
    // measureDissipation: also the energy books (liquidPower; a pass over every cell).
    virtual void step(double angle, double omega, bool measureTorque = false, bool measureDissipation = false) = 0;
    // The particles each step() from now on couples: resolved ones laid over walls and paddle as
    // PSM spheres (coupling::ParticleOverlay), unresolved ones by their drag over a kernel of
    // `kernelHalfWidth` cells with the reaction as a body force (a forced kernel then runs);
    // every rank gets them all. Empty: none. The liquid's books (liquidTorques) do not count
    // what particles exchange.
    // Bodies: the shapes of the particles with body >= 0 (coupling::ParticleOverlay's Body).
    virtual void setParticles(const std::vector<FlowParticle>& particles, double kernelHalfWidth = 1.5,
                              const std::vector<FlowBody>& bodies = {}) = 0;
    // Collective: the fluid's force and torque on each particle (setParticles' order; nothing on a
    // body's particles), then on each body (torque about its centre), that the last step
    // exchanged, summed over the ranks.
    virtual std::vector<FlowParticleLoad> particleLoads() const = 0;
    // The paddle's solid at `angle` without a step (step() places it itself).
    virtual void placePaddle(double angle) = 0;
    virtual long long steps() const = 0;
    virtual void setSteps(long long steps) = 0;
    // Collective over the communicator:
    // Torque of the fluid on the paddle about the shaft (N·m, +z) in the last step that
    // measured it, summed over the ranks.
    virtual double paddleTorque() const = 0;
    // The liquid's books of that step: what changed its angular momentum, each about the shaft
    // (N·m, +z, on the liquid; lbm::linkTorque). Their sum is the step's change of the liquid's
    // angular momentum, exactly (tests/lbm MomentumBudget).
    virtual LiquidTorques liquidTorques() const = 0;
    // The energy books of the last step that measured the dissipation, summed over the ranks.
    virtual LiquidPower liquidPower() const = 0;
    // The liquid's angular momentum about the shaft now (kg m²/s; cells with ε < 1).
    virtual double liquidAngularMomentum() const = 0;
    virtual FlowMeans means() const = 0;
    virtual FlowSample sample(const std::array<double, 3>& point) const = 0;
    // Mean of cylindrical velocity components (u_r, u_θ, u_z; m/s), speed and p over the cells
    // whose centres lie in the ring z0 ± halfHeight, r ∈ [r0, r1].
    virtual std::array<double, 5> ringMean(double z0, double halfHeight, double r0, double r1) const = 0;
    // Sums over the liquid cells (ε = 0) of the layer holding height z (m above the vessel
    // bottom), per radial bin of one cell from the axis ([k dx, (k + 1) dx)): u_r, u_θ, u_z (m/s)
    // and the count. Azimuthal sums: divided by the count they are the bin's means.
    virtual std::vector<std::array<double, 4>> radialSums(double z) const = 0;
    virtual void writeFields(const std::filesystem::path& pvti) const = 0;
    // Every cell of this rank (its ghost layers too) at the equilibrium of the velocity and
    // pressure that `at` gives at the cell's centre (SI, as sample() returns them), stored for the
    // parity of steps(): a flow started from fields (mapFields).
    virtual void setEquilibrium(const std::function<FlowSample(const std::array<double, 3>&)>& at) = 0;
    // This rank's restart state in `folder`; returns the file name (one per rank).
    virtual std::string writeState(const std::filesystem::path& folder) const = 0;
    virtual void readState(const std::filesystem::path& folder) = 0;
    // Cells of the whole lattice and of this rank's box (ghosts included), and the blade's
    // annulus cells on this rank (recomputed each step).
    virtual double cells() const = 0;
    virtual std::size_t localCells() const = 0;
    virtual std::size_t annulusCells() const = 0;
};

// Throws Error for an unknown operator; collective (voxelises each rank's slab).
std::unique_ptr<VesselFlow> makeVesselFlow(const FlowSetup& setup, MPI_Comm comm);

// The state file of `rank` in a time folder.
std::string stateFileName(int rank);

// Bytes a lattice cell of the solver holds while stepping: populations (19, fp32 or fp64), the
// solid fraction (fp32) and the solid flags (one byte). Libraries, the paddle's tables and a
// time folder's pieces come on top (spinUpFlow prints the peak it measured).
double bytesPerCell(bool doublePrecision);

} // namespace tabletsim::flow
