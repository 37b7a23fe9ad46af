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
#include "core/Case.h"
#include "dem/ContactLaw.h"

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

void runDissolveTablet(const Case& c, MPI_Comm comm, bool dryRun);

} // namespace tabletsim::dissolution
