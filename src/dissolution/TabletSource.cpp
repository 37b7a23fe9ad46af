#include "TabletSource.h"

#include "core/Error.h"
#include "core/NumberText.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace tabletsim::dissolution {

namespace fs = std::filesystem;

CompactedTablet findCompactedTablet(const Case& c, const TabletSource& t, const std::string& file) {
    const auto refuse = [&](const std::string& what) {
        throw InputError(file + ": error: key 'particles.tablet.case': " + what);
    };
    const fs::path dir = t.compactionCase.is_absolute() ? t.compactionCase : c.root() / t.compactionCase;
    if (!fs::is_directory(dir / "system"))
        refuse(dir.string() + " is not a case directory (no system/): name the compaction case, relative to " +
               fs::absolute(c.root()).string());
    const std::vector<io::TimeEntry> times = io::listTimes(dir / "compaction");
    if (times.empty()) refuse(dir.string() + " has no compaction/<t>/ folder: run compactTablet there first");
    CompactedTablet r;
    r.folder = times.back().folder;
    r.info = io::readTimeInfo(r.folder); // a restart or bonds file changed since: refused here
    const std::string stage = r.info.extra["stage"] ? r.info.extra["stage"].as<std::string>() : "";
    if (stage != "ejected")
        refuse(r.folder.string() + " holds the " + (stage.empty() ? "unknown" : stage) +
               " stage, not an ejected tablet: run compactTablet there to the end first");
    const YAML::Node tablet = YAML::LoadFile((r.folder / "tablet.yaml").string());
    if (tablet["form"].as<std::string>("") != "tablet")
        refuse(r.folder.string() + "/tablet.yaml: the compact is a " + tablet["form"].as<std::string>("?") +
               ", not a tablet (its bonds do not hold it out of the die): compact it with bonds (dem.yaml bonds)");
    if (!fs::exists(r.folder / "bonds.state"))
        refuse(r.folder.string() + " has no bonds.state: compact it with bonds (dem.yaml bonds)");
    r.particles = tablet["particleCount"].as<long long>();
    r.diameter = tablet["diameter"].as<double>();
    r.height = tablet["height"].as<double>();
    r.dem = dem::readDemCase(Case(dir));
    if (!r.dem.dem.bonds.on())
        refuse(dir.string() + "/system/dem.yaml has bonds: {type: none} now, but the tablet was pressed with bonds: "
                              "restore its bonds section (the tablet's bonds.state needs it)");
    return r;
}

double liftOntoBowl(const std::vector<double>& x, const std::vector<double>& radius, const UspDimensions& dims,
                    double gap, const std::string& file) {
    // The bowl is the sphere of the vessel's radius about (0, 0, R): a particle lies inside it
    // while its centre is within R − r of that point.
    const double R = dims.vesselRadius();
    double lift = -1e300, top = -1e300, widest = 0;
    for (std::size_t i = 0; i < radius.size(); ++i) {
        const double rho = std::hypot(x[3 * i], x[3 * i + 1]), inner = R - radius[i];
        widest = std::max(widest, rho + radius[i]);
        if (rho >= inner)
            throw InputError(file + ": error: key 'particles.tablet': the tablet reaches " +
                             exactText(rho + radius[i]) + " m from the vessel's axis, as wide as the vessel (radius " +
                             exactText(R) +
                             " m): place it nearer the axis (particles.tablet.position) or press a smaller one");
        lift = std::max(lift, R - std::sqrt(inner * inner - rho * rho) - x[3 * i + 2] + gap);
    }
    for (std::size_t i = 0; i < radius.size(); ++i) top = std::max(top, x[3 * i + 2] + lift + radius[i]);
    if (top >= dims.bladeClearance)
        throw InputError(file + ": error: key 'particles.tablet': set down on the bowl the tablet (" +
                         exactText(2 * widest) + " m across at most) stands " + exactText(top) +
                         " m high, up to the blade's bottom edge (" + exactText(dims.bladeClearance) +
                         " m): place it nearer the axis, tilt it less, or press a smaller one");
    return lift;
}

} // namespace tabletsim::dissolution
