// compactTablet: pours the formulation of system/dem.yaml into the die of
// system/compression.yaml, presses it to the stop, holds, unloads and ejects it, with LIGGGHTS
// in-process. Writes compaction/<t>/ (particles, LIGGGHTS restart, tablet.yaml) and
// postProcessing/compaction/0/ (punch.csv, force–displacement and Heckel plots, heckel.yaml).
#include "core/Application.h"
#include "core/Decomposition.h"
#include "core/Log.h"
#include "dem/Compaction.h"
#include "dem/DemSettings.h"

#include <mpi.h>

#include <iomanip>

using namespace tabletsim;

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "compactTablet",
        .description =
            "Compacts a tablet with LIGGGHTS: pour into the die, press to the stop (force, displacement or solid\n"
            "fraction), hold, unload, eject. Reads system/dem.yaml and system/compression.yaml (over the defaults in\n"
            "$TABLETSIM_DIR/etc) and system/geometry.yaml for the die; writes compaction/<t>/ and "
            "postProcessing/compaction/0/.",
        .needsMpi = true};
    return runApplication(argc, argv, spec, [](Application& app) {
        const Case& c = app.runCase();
        if (app.parallel()) {
            // LIGGGHTS splits the box itself; the rank count must still be the case's.
            const Dict decompose = c.dictionary("decompose");
            checkRanks(readDecomposition(decompose), app.ranks(), decompose);
        }
        const dem::DemCase input = dem::readDemCase(c);
        const dem::DemSettings& dem = input.dem;
        const dem::CompressionSettings& compression = input.compression;
        const dem::CompactionPlan& plan = input.plan;

        auto& o = Log::out();
        o << std::setprecision(5) << "Die: diameter " << 2e3 * plan.dieRadius << " mm, depth " << plan.dieDepth * 1e3
          << " mm (" << (plan.dieStl.empty() ? "cylinder" : plan.dieStl) << ")\nFill: " << plan.particleCount
          << " particles, " << std::setprecision(10) << plan.mass << std::setprecision(5) << " kg, "
          << plan.solidVolume * 1e9 << " mm^3 of solid\n";
        for (const auto& k : plan.classes)
            o << "  " << std::left << std::setw(16) << dem.types[k.type - 1].name << std::right << std::setw(8)
              << k.count << " of radius " << k.radius * 1e3 << " mm, " << k.density << " kg/m^3\n";
        o << "Contact model " << dem.contact.type << "; stiffest contact: " << plan.contact.branch << ", contact time "
          << plan.contact.seconds << " s\nDEM time step " << plan.timeStep << " s ("
          << (compression.timeStep > 0 ? "given" : "auto") << ", " << plan.contact.seconds / plan.timeStep
          << " steps per contact)\nLIGGGHTS seed " << plan.seed << " (packingSeed " << compression.packingSeed << ")\n";
        if (app.dryRun()) {
            o << "\n-dry-run: nothing computed, nothing written\n";
            return;
        }
        dem::runCompaction(c, MPI_COMM_WORLD, dem, compression, plan);
    });
}
