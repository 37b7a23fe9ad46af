// dissolveTablet: particles in the developed flow of the USP Apparatus 2 vessel, coupled both
// ways each lattice step (resolved PSM spheres or unresolved drag; LIGGGHTS for the particles
// with the vessel and the turning paddle as its walls). Starts from the latest spinUpFlow time
// folder (or continues its own); writes <t>/ (flow, LIGGGHTS restart, particles), dissolveTablet.pvd
// and postProcessing/particles/.
#include "core/Application.h"
#include "dissolution/DissolveTablet.h"

#include <mpi.h>

using namespace tabletsim;

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "dissolveTablet",
        .description =
            "Puts particles into the developed flow of the latest spinUpFlow time folder (a heap settled on the\n"
            "vessel bottom, system/dissolution.yaml particles) and couples them with the flow each lattice step until\n"
            "control.yaml dissolution.endTime of release time; continues from its own latest time folder. Writes\n"
            "<t>/, dissolveTablet.pvd, postProcessing/particles/<t>/ and liggghts/ (LIGGGHTS' input, log, meshes).",
        .options = {{"anyFlow", "",
                     "start from a flow that is not developed (benchmarks: a release into it is no dissolution test)"}},
        .needsMpi = true};
    return runApplication(argc, argv, spec, [](Application& app) {
        dissolution::runDissolveTablet(app.runCase(), MPI_COMM_WORLD, app.dryRun(), !app.has("anyFlow"));
    });
}
