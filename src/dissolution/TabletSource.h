#pragma once
// The compacted tablet as dissolveTablet's particles (dissolution.yaml particles.tablet): the
// hand-off from compactTablet (docs/compaction.md) read and checked, and where the tablet goes
// down in the vessel. The coupled stage keeps the compaction's contact law, DEM step and bonds
// (the tablet is what the press made; docs/validation.md says what that costs).
#include "DissolutionSettings.h"
#include "core/Case.h"
#include "dem/Compaction.h"
#include "geometry/UspGeometry.h"
#include "io/TimeFolder.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tabletsim::dissolution {

struct CompactedTablet {
    std::filesystem::path folder; // the compaction/<t>/ with the ejected tablet
    io::TimeInfo info;            // its time.yaml, state files verified
    dem::DemCase dem;             // the compaction case's dem.yaml, compression.yaml and plan
    long long particles = 0;
    double diameter = 0, height = 0; // m, of its envelope (tablet.yaml)
};

// The latest compaction/<t>/ of the case particles.tablet.case names (relative to `c`). Refuses
// (InputError naming `file` and the key, or the folder and what to run) a missing case, no
// compaction folder, a compaction that did not reach ejection, a changed restart or bonds file
// (checksums), a compact that is a powder heap or has no bonds.
CompactedTablet findCompactedTablet(const Case& c, const TabletSource& t, const std::string& file);

// How far to lift particles at x (3 per particle), radius, so that every one lies inside the
// vessel (no part below the bowl's surface) with `gap` to spare at the nearest: the smallest
// shift along z. Refuses (InputError naming `file`) particles wider than the bowl at any height
// and a tablet whose top would then reach the paddle's blade.
double liftOntoBowl(const std::vector<double>& x, const std::vector<double>& radius, const UspDimensions& dims,
                    double gap, const std::string& file);

} // namespace tabletsim::dissolution
