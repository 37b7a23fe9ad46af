// mapFields: starts a case's flow from the fields of another case's time folder (any resolution,
// operator, precision or rank count), as OpenFOAM's mapFields does: velocity and pressure
// interpolated onto this case's lattice, populations at their equilibrium. Writes the time folder
// of the source's time and paddle angle; spinUpFlow continues from it.
#include "core/Application.h"
#include "core/Error.h"
#include "flow/SpinUp.h"

#include <mpi.h>

using namespace tabletsim;

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "mapFields",
        .description =
            "Maps the flow of another case's spinUpFlow time folder onto this case's lattice (trilinear, at\n"
            "equilibrium) and writes it as this case's time folder of the same time and paddle angle, from which\n"
            "spinUpFlow continues: e.g. a fine lattice started from a developed coarse flow.",
        .options = {{"sourceTime", "TIME", "the source's time folder (default: latestTime)"}},
        .positional = "SOURCECASE",
        .needsMpi = true};
    return runApplication(argc, argv, spec, [](Application& app) {
        if (app.positional().size() != 1)
            throw InputError("give one source case: mapFields SOURCECASE [-sourceTime TIME] [-case DIR]");
        flow::mapFields(app.runCase(), app.positional()[0], app.has("sourceTime") ? app.value("sourceTime") : "latestTime",
                        MPI_COMM_WORLD, app.dryRun());
    });
}
