// checkCase: reads every dictionary and STL of a case, reports every error it finds (file,
// line, key, valid choices), the defaults in use, and the derived numbers: geometry bounds,
// lattice size, lattice units and memory. Computes nothing heavy: it runs in well under 1 s.
#include "core/Application.h"
#include "core/Control.h"
#include "core/Decomposition.h"
#include "core/Error.h"
#include "core/Log.h"
#include "dem/Compaction.h"
#include "dem/DemSettings.h"
#include "dissolution/DissolutionSettings.h"
#include "dissolution/DissolveTablet.h"
#include "geometry/UspGeometry.h"
#include "lbm/FluidSettings.h"
#include "flow/Throughput.h"
#include "flow/VesselFlow.h"
#include "flow/VesselLattice.h"
#include "lbm/StabilityMap.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <optional>
#include <sstream>

using namespace tabletsim;
namespace fs = std::filesystem;

namespace {

struct CaseContents {
    std::optional<UspDimensions> geometry;
    std::optional<Control> control;
    std::optional<lbm::FluidSettings> fluid;
    std::optional<dem::DemSettings> dem;
    std::optional<dem::CompressionSettings> compression;
    std::optional<dissolution::DissolutionSettings> dissolution;
    std::optional<Decomposition> decompose;
    std::vector<std::string> warnings;
};

// Each dictionary's reader; a new dictionary is one line here.
using Reader = std::function<void(const Dict&, CaseContents&)>;
const std::vector<std::pair<std::string, Reader>>& readers() {
    static const std::vector<std::pair<std::string, Reader>> r{
        {"geometry", [](const Dict& d, CaseContents& c) { c.geometry = readUspDimensions(d, c.warnings); }},
        {"control", [](const Dict& d, CaseContents& c) { c.control = readControl(d); }},
        {"fluid", [](const Dict& d, CaseContents& c) { c.fluid = lbm::readFluidSettings(d); }},
        {"dem", [](const Dict& d, CaseContents& c) { c.dem = dem::readDemSettings(d); }},
        {"compression", [](const Dict& d, CaseContents& c) { c.compression = dem::readCompressionSettings(d); }},
        {"dissolution",
         [](const Dict& d, CaseContents& c) { c.dissolution = dissolution::readDissolutionSettings(d); }},
        {"decompose", [](const Dict& d, CaseContents& c) { c.decompose = readDecomposition(d); }},
    };
    return r;
}

std::string bytes(double b) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1);
    if (b >= 1e9)
        s << b / 1e9 << " GB";
    else if (b >= 1e6)
        s << b / 1e6 << " MB";
    else
        s << b / 1e3 << " kB";
    return s.str();
}

void reportStl(const fs::path& file, std::ostream& o, int& errors) {
    const std::string name = file.filename().string();
    try {
        const TriangleMesh mesh = readStl(file);
        const Bounds b = mesh.bounds();
        o << "  " << std::left << std::setw(12) << name << std::right << std::setw(8) << mesh.triangles.size()
          << " triangles  x [" << b.min.x << ", " << b.max.x << "]  y [" << b.min.y << ", " << b.max.y << "]  z ["
          << b.min.z << ", " << b.max.z << "] m";
        // The vessel and paddle are voxelised and must be closed; die and punch are walls.
        if (name == "vessel.stl" || name == "paddle.stl") {
            const SurfaceCheck check = checkClosed(mesh, file.string());
            o << "  closed";
            // The paddle's blade and shaft are overlapping shells: only the vessel's volume means much.
            if (name == "vessel.stl")
                o << ", " << std::setprecision(5) << closedVolume(mesh) * 1e6 << " mL" << std::setprecision(6);
            for (const auto& w : check.warnings) Log::warning(w);
        }
        o << '\n';
    } catch (const Error& e) {
        o << "  " << name << ": ERROR\n";
        o << e.what() << "\n\n";
        ++errors;
    }
}

std::string caseName(const Case& c) {
    std::string s = fs::absolute(c.root()).lexically_normal().string();
    if (s.size() > 1 && s.back() == '/') s.pop_back();
    return s;
}

} // namespace

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "checkCase",
        .description =
            "Checks a case: reads every dictionary in system/ (over the defaults in $TABLETSIM_DIR/etc) and every\n"
            "STL in constant/geometry/, reports each error with file, line and valid choices, the defaults in use and\n"
            "the derived numbers (geometry, lattice, memory). Exits non-zero when anything is wrong.",
        .options = {
            {"dictionaries", "", "also print every dictionary as the applications see it (defaults filled in)"}}};
    return runApplication(argc, argv, spec, [](Application& app) {
        const Case& c = app.runCase();
        auto& o = Log::out();
        CaseContents contents;
        int errors = 0;

        o << "Dictionaries\n";
        std::vector<std::pair<std::string, Dict>> read;
        for (const auto& [name, reader] : readers()) {
            const std::string shown = "system/" + name + ".yaml";
            try {
                const Dict d = c.dictionary(name);
                reader(d, contents);
                d.checkUnknown();
                o << "  " << std::left << std::setw(26) << shown
                  << (c.hasDictionary(name) ? "ok" : "absent: defaults of etc/" + name + ".yaml") << '\n';
                read.emplace_back(name, d);
            } catch (const InputError& e) {
                o << "  " << std::left << std::setw(26) << shown << "ERROR\n";
                o << e.what() << "\n\n";
                ++errors;
            }
        }
        if (contents.decompose && app.parallel())
            checkRanks(*contents.decompose, app.ranks(), c.dictionary("decompose"));

        o << "\nDefaults in use (from " << etcDir().string() << ")\n";
        for (const auto& [name, d] : read) {
            if (!c.hasDictionary(name)) continue; // absent: all of etc/<name>.yaml
            std::string line;
            for (const auto& [key, value] : d.defaultsUsed()) line += (line.empty() ? "" : ", ") + key + " = " + value;
            if (!line.empty()) o << "  " << name << ": " << line << '\n';
        }
        if (app.has("dictionaries"))
            for (const auto& [name, d] : read) o << "\n# " << name << ".yaml\n" << d.merged() << '\n';

        o << "\nGeometry (constant/geometry)\n";
        const fs::path geometryDir = c.constant("geometry");
        if (fs::is_directory(geometryDir)) {
            std::vector<fs::path> stls;
            for (const auto& e : fs::directory_iterator(geometryDir))
                if (e.path().extension() == ".stl") stls.push_back(e.path());
            std::sort(stls.begin(), stls.end());
            for (const auto& f : stls) reportStl(f, o, errors);
            if (stls.empty()) o << "  no STL files (makeUspGeometry writes them)\n";
        } else {
            o << "  no constant/geometry/ yet (makeUspGeometry writes it)\n";
        }

        for (const auto& w : contents.warnings) Log::warning(w);

        if (contents.geometry && contents.fluid) {
            const UspDimensions& g = *contents.geometry;
            const lbm::FluidSettings& f = *contents.fluid;
            const lbm::LatticeUnits u = lbm::latticeUnits(f, g.vesselDiameter, 0.5 * g.topChord);
            // The lattice spinUpFlow builds (flow/VesselLattice.h).
            const flow::VesselLattice lattice = flow::vesselLattice(g, u.dx);
            const long nxy = lattice.box.n[0], nz = lattice.box.n[2];
            const double cells = double(lattice.box.cells());
            const double liquidCells = g.fillVolume / (u.dx * u.dx * u.dx);
            const int precision = f.doublePrecision ? 8 : 4;
            // No concentration lattice without something that dissolves.
            bool concentration = false;
            if (contents.dem)
                for (const auto& t : contents.dem->types)
                    concentration |= t.role == "api" || t.role == "solubleExcipient";
            // The flow solver's own layout (+ D3Q7 concentration when dissolving); spinUpFlow prints
            // the peak it measured.
            const double perCell = flow::bytesPerCell(f.doublePrecision) + (concentration ? 7.0 * precision : 0.0);
            o << "\nLattice\n"
              << std::setprecision(4) << "  dx = " << u.dx * 1e3 << " mm, box " << nxy << " x " << nxy << " x " << nz
              << " = " << cells << " cells (" << liquidCells << " in the liquid)\n"
              << "  tip speed " << u.tipSpeed << " m/s at " << f.rpm << " rpm, dt = " << u.dt << " s, "
              << u.stepsPerRevolution << " steps per revolution\n"
              << "  tau - 1/2 = " << u.tau - 0.5 << ", Ma = " << u.mach << ", cell Reynolds number " << u.cellReynolds
              << "\n  collision " << f.collision << (f.les ? " + Smagorinsky LES" : "") << ", "
              << (f.doublePrecision ? "fp64" : "fp32") << "\n"
              << "  solid term: weighting " << lbm::solidWeightingNames[std::size_t(f.solidWeighting)]
              << ", covered cells relax " << f.coveredRelaxation << " of the bounced part\n"
              << "  memory: " << perCell << " bytes per cell" << (concentration ? " (flow + concentration)" : "")
              << " -> " << bytes(perCell * cells) << '\n';
            // The run time from the throughput lbmThroughput measured here (or the documented default).
            const flow::Throughput throughput = flow::readThroughput();
            const double mlups = flow::expectedVesselMlups(throughput, f);
            if (contents.control && mlups > 0) {
                const double steps = contents.control->spinUp.endTime / u.dt;
                const double seconds = steps * cells / (mlups * 1e6);
                o << "  run time: " << formatClock(seconds) << " for spinUp.endTime " << contents.control->spinUp.endTime
                  << " s (" << steps << " steps at " << mlups << " MLUPS), "
                  << formatClock(u.stepsPerRevolution * cells / (mlups * 1e6)) << " per revolution\n"
                  << "    throughput from " << throughput.source << '\n';
            }
            // The limit comes from the measured map in etc/, not from a guessed constant.
            const lbm::StabilityMap map = lbm::readStabilityMap(Dict::read(etcDir() / "stabilityMap.yaml"));
            const lbm::StabilityVerdict verdict = lbm::judgeStability(map, f, u.tau - 0.5, u.mach);
            if (verdict.stable) {
                o << "  stability: inside the measured map (tau - 1/2 >= " << verdict.limit << " for " << f.collision
                  << (f.les ? " + LES" : "") << " at this Ma; docs/stability.md)\n";
            } else {
                o << "  stability: REFUSED\n\n"
                  << c.system("fluid").string() << ": error: " << verdict.message << "\n\n";
                ++errors;
            }
        }
        // --- DEM (compactTablet): derived numbers; the step and fill checks compactTablet makes. ---
        if (contents.dem && contents.compression) {
            try {
                const dem::CompactionPlan p =
                    dem::planCompaction(c, *contents.dem, *contents.compression, c.dictionary("compression"));
                o << "\nCompaction (DEM)\n"
                  << std::setprecision(4) << "  die " << 2e3 * p.dieRadius << " mm x " << p.dieDepth * 1e3 << " mm, "
                  << p.particleCount << " particles, " << p.mass * 1e6
                  << " mg\n  stiffest contact: " << p.contact.branch << ", " << p.contact.seconds << " s; DEM step "
                  << p.timeStep << " s\n";
                const dem::BondSettings& b = contents.dem->bonds;
                o << "  bonds: " << b.type;
                if (!b.on()) o << " (the compact holds by friction only: no tablet out of the die)\n";
                else
                    o << " (Potyondy & Cundall), formed at every contact at the end of the hold, radius "
                      << b.radiusMultiplier << " x the overlap circle, damping ratio " << b.dampingRatio
                      << ", moment contribution " << b.momentContribution << ", rest after ejection " << b.restTime
                      << " s; wet strength " << b.wetStrengthFraction << " of dry at wetness " << b.fullyWetAt << '\n';
                for (const auto& pair : b.pairs) {
                    o << "    " << contents.dem->types[pair.typeA].name << "-" << contents.dem->types[pair.typeB].name
                      << ": normal stiffness ";
                    if (pair.youngsModulus > 0)
                        o << "E/(r_i + r_j) per area, E " << pair.youngsModulus << " Pa (breaks at a strain of "
                          << pair.tensileStrength / pair.youngsModulus << ")";
                    else
                        o << "its contact's unloading stiffness where it forms";
                    o << ", shear/normal " << pair.shearStiffnessRatio << ", tensile strength " << pair.tensileStrength
                      << " Pa, shear strength " << pair.shearStrength << " Pa\n";
                }
            } catch (const InputError& e) {
                o << "\nCompaction (DEM): ERROR\n" << e.what() << "\n\n";
                ++errors;
            }
        }
        // --- Particles in the flow: each size class's coupling mode on the flow's cells. ---
        if (contents.dissolution && contents.fluid && contents.geometry) {
            const dissolution::DissolutionSettings& d = *contents.dissolution;
            const lbm::LatticeUnits u =
                lbm::latticeUnits(*contents.fluid, contents.geometry->vesselDiameter, 0.5 * contents.geometry->topChord);
            const double dx = u.dx;
            o << "\nParticles in the flow (dissolution.yaml coupling)\n"
              << "  resolved (PSM) from " << d.resolvedDiameter << " cells across; smaller: unresolved, " << d.drag
              << " drag over a kernel of half-width max(" << d.kernelHalfWidth << ", d) cells; at least " << d.demSubSteps
              << " DEM steps per coupling step\n";
            if (contents.dem)
                for (const auto& t : contents.dem->types)
                    for (const auto& [radius, fraction] : dem::sizeClasses(t.size))
                        o << "  " << std::left << std::setw(14) << t.name << std::right << " d = " << std::setprecision(4)
                          << 2e3 * radius << " mm = " << 2 * radius / dx << " cells: "
                          << (dissolution::resolved(d, 2 * radius, dx) ? "resolved" : "unresolved") << " ("
                          << 100 * fraction << " % of its mass)\n";
            const flow::Throughput throughput = flow::readThroughput();
            const double mlups = flow::expectedVesselMlups(throughput, *contents.fluid);
            // The wall time per simulated second of the lattice and of `count` particles' DEM.
            const auto wallTime = [&](const dissolution::DemStepPlan& plan, long long count, double perParticleStep,
                                      const std::string& what) {
                if (mlups <= 0) return;
                const double cells = double(flow::vesselLattice(*contents.geometry, dx).box.cells());
                const double lattice = cells / (mlups * 1e6) / u.dt;
                o << "  wall time per simulated second: lattice " << formatClock(lattice) << " at " << mlups << " MLUPS";
                if (perParticleStep > 0) {
                    // The DEM runs on one thread whatever the lattice's threads (LIGGGHTS in-process).
                    const double dem = perParticleStep * double(count) * double(plan.subSteps) / u.dt;
                    o << ", DEM " << formatClock(dem) << " (" << count << " " << what << ", " << perParticleStep
                      << " s a particle-step), together " << formatClock(lattice + dem) << "\n";
                } else {
                    o << ", the DEM's " << double(plan.subSteps) / u.dt << " steps on top\n";
                }
            };
            try {
                if (d.source == "tablet") {
                    const dissolution::CompactedTablet t =
                        dissolution::findCompactedTablet(c, d.tablet, "system/dissolution.yaml");
                    const dissolution::DemStepPlan plan = dissolution::tabletStepPlan(d, t, u.dt);
                    o << std::setprecision(4) << "  tablet (dissolveTablet): " << t.folder.string() << ", "
                      << t.particles << " particles, " << t.diameter * 1e3 << " mm across = " << t.diameter / dx
                      << " cells, " << t.height * 1e3 << " mm thick: one body to the flow while its bonds hold"
                      << (t.diameter / dx < d.resolvedDiameter ? " (narrower than coupling.resolvedDiameter: its "
                                                                 "shape is coarse on these cells)"
                                                               : "")
                      << "\n  DEM: the compaction's " << t.dem.dem.contact.type << " contacts and "
                      << t.dem.dem.bonds.type << " bonds, " << plan.subSteps << " steps of " << plan.dt
                      << " s per lattice step\n";
                    wallTime(plan, t.particles, throughput.demTabletParticleStep, "particles of the tablet");
                } else {
                    const dissolution::HeapSource& h = d.heap;
                    const dissolution::HeapRegion r = dissolution::heapRegion(h, *contents.geometry);
                    const dissolution::DemStepPlan plan = dissolution::demStepPlan(d, u.dt, u.tipSpeed);
                    o << std::setprecision(4) << "  heap (dissolveTablet): " << h.count << " spheres of d = "
                      << 2e3 * h.radius << " mm = " << 2 * h.radius / dx << " cells, "
                      << (dissolution::resolved(d, 2 * h.radius, dx) ? "resolved" : "unresolved")
                      << ", inserted within r < " << r.radius * 1e3 << " mm from z = " << r.bottom * 1e3 << " to "
                      << r.top * 1e3 << " mm\n"
                      << "  DEM: " << plan.contact.branch << ", contact time " << plan.contact.seconds << " s; "
                      << plan.subSteps << " steps of " << plan.dt << " s per lattice step ("
                      << plan.contact.seconds / plan.dt << " per contact), " << double(plan.subSteps) / u.dt
                      << " DEM steps per simulated second\n";
                    wallTime(plan, h.count, throughput.demParticleStep, "particles moving");
                    dissolution::checkParticles(d, *contents.geometry, "system/dissolution.yaml");
                }
            } catch (const InputError& e) {
                o << "  ERROR\n" << e.what() << "\n\n";
                ++errors;
            }
        }
        // --- end of the DEM block ---
        if (errors > 0)
            throw InputError(std::to_string(errors) + " error" + (errors > 1 ? "s" : "") +
                             " in the case (see above); nothing was changed");
        o << "\nCase " << caseName(c) << ": no errors\n";
    });
}
