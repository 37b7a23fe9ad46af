#pragma once
// dissolveTablet's whole run (issue 14): the developed flow of the case's latest spinUpFlow time
// folder, particles put into it at release (t = 0; a heap settled on the vessel bottom without
// flow), and the two coupled both ways each lattice step: resolved particles as PSM spheres over
// walls and paddle, smaller ones by a drag closure (dissolution.yaml coupling), LIGGGHTS stepping
// them under the fluid's loads with the vessel and the turning paddle as its meshes. Writes time
// folders on the flow's clock (flow state, LIGGGHTS restart, U.pvti, paddle.vtp, particles.vtp;
// time.yaml with the release clock), dissolveTablet.pvd and postProcessing/particles/; a killed
// or stopped run continues from its last time folder.
#include "DissolutionSettings.h"
#include "TabletSource.h"
#include "core/Case.h"
#include "dem/ContactLaw.h"
#include "geometry/UspGeometry.h"

#include <mpi.h>

namespace tabletsim::dissolution {

// How LIGGGHTS steps inside one lattice step: Hertz contacts (dissolution.yaml contact) resolved
// by stepsPerContact steps of the shorter of the Rayleigh time and the Hertz impact at the
// paddle's tip speed, and at least coupling.demSubSteps steps.
struct DemStepPlan {
    dem::ContactTime contact;
    long long subSteps = 0; // DEM steps per lattice step
    double dt = 0;          // s, the lattice step / subSteps
};
DemStepPlan demStepPlan(const DissolutionSettings& d, double latticeDt, double tipSpeed);
// A compacted tablet's: the compaction's step (its contacts and bonds are what the press made),
// at least coupling.demSubSteps a lattice step.
DemStepPlan tabletStepPlan(const DissolutionSettings& d, const CompactedTablet& t, double latticeDt);

// The heap of particles.heap as dissolveTablet inserts it: a cylinder on the axis from just above
// the bowl, as high as a loose fill (solid fraction 0.15) of `count` spheres.
struct HeapRegion {
    double radius = 0, bottom = 0, top = 0; // m
};
HeapRegion heapRegion(const HeapSource& h, const UspDimensions& dims);

// Refuses (InputError naming `file` and the key) particles the coupled run cannot take: a heap
// wider than the vessel's bottom or reaching the paddle. (No unresolved particle is too large
// for its kernel: the kernel widens to the particle's diameter, UnresolvedCoupling.h.)
void checkParticles(const DissolutionSettings& d, const UspDimensions& dims, const std::string& file);

// requireDeveloped false: any spinUpFlow folder will do (bench/coupledStep times the steps).
void runDissolveTablet(const Case& c, MPI_Comm comm, bool dryRun, bool requireDeveloped = true);

} // namespace tabletsim::dissolution
