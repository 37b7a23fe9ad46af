// strengthTest: the diametral compression test of a compacted tablet (Fell & Newton 1970). Reads
// the latest compaction/<t>/ holding the ejected tablet (or -time T), its LIGGGHTS restart and
// bonds, and presses it between two platens across its diameter; writes
// postProcessing/strengthTest/<t>/ (diametral.csv, strength.yaml, particles.vtp).
#include "core/Application.h"
#include "core/Decomposition.h"
#include "core/Error.h"
#include "core/Log.h"
#include "dem/Compaction.h"
#include "dem/DemSettings.h"
#include "dem/StrengthTest.h"
#include "io/TimeFolder.h"

#include <mpi.h>

using namespace tabletsim;

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "strengthTest",
        .description = "Diametral compression test of the ejected tablet in compaction/<t>/ (the latest, or -time T):\n"
                       "tensile strength 2F/(pi D h) and the failure mode. Reads system/dem.yaml and\n"
                       "system/compression.yaml (diametralTest:); writes postProcessing/strengthTest/<t>/.",
        .options = {{"time", "T", "the compaction folder of the tablet (default: the latest ejected one)"},
                    {"wetness", "W", "set every particle this wet (0 dry .. 1 soaked) before the test"}},
        .needsMpi = true};
    return runApplication(argc, argv, spec, [](Application& app) {
        const Case& c = app.runCase();
        if (app.parallel()) {
            const Dict decompose = c.dictionary("decompose");
            checkRanks(readDecomposition(decompose), app.ranks(), decompose);
        }
        const dem::DemCase input = dem::readDemCase(c);
        const dem::DemSettings& dem = input.dem;
        const dem::CompressionSettings& compression = input.compression;
        const dem::CompactionPlan& plan = input.plan;
        const double wetness = app.number("wetness").value_or(0.0);
        if (wetness < 0 || wetness > 1) throw InputError("-wetness " + std::to_string(wetness) + ": give 0 .. 1");
        // The tablet: the latest ejected compaction folder, or the one of -time.
        std::optional<io::TimeEntry> tablet;
        for (const auto& e : io::listTimes(c.root() / "compaction")) {
            const io::TimeInfo info = io::readTimeInfo(e.folder, false);
            const bool ejected = info.extra["stage"] && info.extra["stage"].as<std::string>() == "ejected";
            if (app.has("time") ? e.folder.filename() == app.value("time") : ejected) tablet = e;
        }
        if (!tablet)
            throw InputError(app.has("time") ? "compaction/" + app.value("time") + " does not exist"
                                             : "no ejected tablet in " + (c.root() / "compaction").string() +
                                                   ": run compactTablet first");
        Log::out() << "Tablet: compaction/" << tablet->folder.filename().string() << "\n";
        if (app.dryRun()) {
            Log::out() << "\n-dry-run: nothing computed, nothing written\n";
            return;
        }
        dem::runDiametralTest(c, MPI_COMM_WORLD, dem, compression, plan, tablet->folder, wetness);
    });
}
