#include "DissolveTablet.h"

#include "core/Control.h"
#include "core/Error.h"
#include "core/Log.h"
#include "core/NumberText.h"
#include "core/TimeLoop.h"
#include "core/TimeName.h"
#include "TabletSource.h"
#include "coupling/BondedBody.h"
#include "coupling/FluidLoads.h"
#include "coupling/InnerInertia.h"
#include "dem/BondNetwork.h"
#include "dem/Compaction.h"
#include "dem/Liggghts.h"
#include "flow/SpinUp.h"
#include "geometry/Stl.h"
#include "io/CsvWriter.h"
#include "io/PvdCollection.h"
#include "io/TimeFolder.h"
#include "io/VtkWriters.h"

#include <atom.h>
#include <fix_mesh_surface.h>
#include <lammps.h>
#include <modify.h>
#include <tri_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <numbers>
#include <optional>

namespace tabletsim::dissolution {

namespace fs = std::filesystem;

namespace {

constexpr double gravity = 9.81;
constexpr double nearAxis = 0.010;   // m: the coning fraction counts particles this close to the axis
constexpr double histogramBin = 2e-3; // m, radial bins of radialHistogram.csv
constexpr int particleType = 1, wallType = 2;

std::string num(double v) { return exactText(v); }

double sphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// The height of the hemispherical bowl's surface at distance rho from the axis.
double bowlHeight(const UspDimensions& d, double rho) {
    const double R = d.vesselRadius();
    return R - std::sqrt(std::max(0.0, R * R - rho * rho));
}

// What every LIGGGHTS of the coupled stage starts with.
std::vector<std::string> preamble() {
    return {"atom_style granular", "atom_modify map array",      "boundary f f f",
            "newton off",          "communicate single vel yes", "units si"};
}

// After particles and contacts: the liquid's loads, the integrator, LIGGGHTS' thermo output.
void appendLoadsAndIntegration(std::vector<std::string>& c) {
    for (const auto& cmd : coupling::FluidLoads::commands()) c.push_back(cmd);
    c.push_back("fix integrate all nve/sphere");
    c.push_back("thermo_style custom step atoms ke");
    c.push_back("thermo_modify lost ignore norm no");
    c.push_back("thermo 100000");
}

// LIGGGHTS' set-up: box (the vessel's width, up to `top`), Hertz contacts, gravity, the liquid's loads, the integrator; a fresh
// run inserts the heap. Walls (vessel, paddle) come separately, their fix ids new at every start
// (see wallCommands).
std::vector<std::string> setupCommands(const DissolutionSettings& d, const flow::FlowSetup& s, const DemStepPlan& plan,
                                       double top, const fs::path& restart) {
    const HeapSource& h = d.heap;
    const double L = s.dims.vesselRadius() + 4 * h.radius;
    std::vector<std::string> c = preamble();
    if (restart.empty()) {
        c.push_back("region domain block " + num(-L) + " " + num(L) + " " + num(-L) + " " + num(L) + " " +
                    num(-4 * h.radius) + " " + num(top + 4 * h.radius) + " units box");
        c.push_back("create_box 2 domain");
    } else {
        c.push_back("read_restart " + restart.string());
    }
    c.push_back("neighbor " + num(h.radius) + " bin");
    // Bins of 6 radii, not LIGGGHTS' half cutoff: every run call makes it bin the static vessel's
    // triangles afresh at the next rebuild, and a coupled run calls run every lattice step.
    c.push_back("neigh_modify delay 0 binsize " + num(10 * h.radius));
    const CoupledContact& k = d.contact;
    // LIGGGHTS refuses E below 5 MPa in SI units unless told the particles are soft on purpose.
    if (k.youngsModulus < 5e6) c.push_back("soft_particles yes");
    c.push_back("fix mE all property/global youngsModulus peratomtype " + num(k.youngsModulus) + " " +
                num(k.youngsModulus));
    c.push_back("fix mNu all property/global poissonsRatio peratomtype " + num(k.poissonRatio) + " " +
                num(k.poissonRatio));
    c.push_back(dem::pairProperty("mRest", "coefficientRestitution", 2, k.restitution));
    c.push_back(dem::pairProperty("mMu", "coefficientFriction", 2, k.friction));
    c.push_back(dem::pairProperty("mMuR", "coefficientRollingFriction", 2, k.rollingFriction));
    c.push_back("pair_style gran model hertz tangential history rolling_friction cdt");
    c.push_back("pair_coeff * *");
    c.push_back("timestep " + num(plan.dt));
    c.push_back("fix gravity all gravity " + num(gravity) + " vector 0.0 0.0 -1.0");
    if (restart.empty()) {
        const HeapRegion r = heapRegion(h, s.dims);
        c.push_back("region heap cylinder z 0 0 " + num(r.radius) + " " + num(r.bottom) + " " + num(r.top) +
                    " units box");
        c.push_back("fix heapTemplate all particletemplate/sphere " + std::to_string(dem::liggghtsSeed(3 * h.seed)) +
                    " atom_type " + std::to_string(particleType) + " density constant " + num(h.density) +
                    " radius constant " + num(h.radius));
        c.push_back("fix heapDistribution all particledistribution/discrete " +
                    std::to_string(dem::liggghtsSeed(3 * h.seed + 1)) + " 1 heapTemplate 1.0");
        c.push_back("fix heapInsert all insert/pack seed " + std::to_string(dem::liggghtsSeed(3 * h.seed + 2)) +
                    " distributiontemplate heapDistribution vel constant 0 0 0 insert_every once overlapcheck yes "
                    "all_in yes particles_in_region " +
                    std::to_string(h.count) + " region heap ntry_mc 10000");
    }
    appendLoadsAndIntegration(c);
    return c;
}

// The vessel and the paddle (written at `angle` into `dir`) as LIGGGHTS walls. The ids carry the
// start's step: a continued run makes them afresh from the meshes at their present place rather
// than restoring a moved mesh from the restart (its particle–wall contact history restarts).
// curvature_tolerant: the facets of shaft and bowl meet at angles under LIGGGHTS' default check.
// The walls' LIGGGHTS atom type and wall/gran model (the heap's Hertz, or a tablet's compaction law).
struct WallContact {
    int type = wallType;
    std::string model = "model hertz tangential history rolling_friction cdt", settings;
};
std::vector<std::string> wallCommands(const fs::path& dir, const std::string& id, const WallContact& w) {
    return {"fix vessel" + id + " all mesh/surface file " + (dir / "vessel.stl").string() + " type " +
                std::to_string(w.type) + " curvature_tolerant yes",
            "fix paddle" + id + " all mesh/surface file " + (dir / ("paddle" + id + ".stl")).string() + " type " +
                std::to_string(w.type) + " curvature_tolerant yes",
            "fix walls" + id + " all wall/gran " + w.model + " mesh n_meshes 2 meshes vessel" + id + " paddle" + id +
                w.settings};
}

// The tablet's LIGGGHTS: its particles and their contact history from `restart` (the set-down
// tablet's, or the coupled run's own), the compaction's contact law and the bonds' fixes,
// gravity, the liquid's loads.
std::vector<std::string> tabletCommands(const CompactedTablet& t, double dt, const fs::path& restart,
                                        const std::vector<std::string>& contactProperties) {
    const dem::CompactionPlan& plan = t.dem.plan;
    std::vector<std::string> c = preamble();
    c.push_back("read_restart " + restart.string());
    c.push_back("neighbor " + num(plan.minRadius) + " bin");
    c.push_back("neigh_modify delay 0 binsize " + num(10 * plan.maxRadius)); // as the heap's (setupCommands)
    c.insert(c.end(), contactProperties.begin(), contactProperties.end());
    c.push_back("timestep " + num(dt));
    c.push_back("fix gravity all gravity " + num(gravity) + " vector 0.0 0.0 -1.0");
    for (const auto& cmd : dem::BondNetwork::commands()) c.push_back(cmd);
    appendLoadsAndIntegration(c);
    return c;
}

// The compacted tablet set down in the vessel, written as the LIGGGHTS restart `out`: the
// compaction's restart read on this rank alone (LIGGGHTS widens the box of a restart with
// per-atom data only serially, `change_box … force`) so that the contact history (EEPA's plastic
// overlaps of the unbonded contacts) goes with it; the box made the vessel's; the tablet turned
// by `tilt` (degrees, about x through its centre of mass), moved over `position` and lowered onto
// the bowl with a tenth of the smallest radius to spare (liftOntoBowl), at rest.
void setDownTablet(const CompactedTablet& t, const flow::FlowSetup& s, const TabletSource& source, double top,
                   const std::vector<std::string>& contactProperties, const fs::path& out, const fs::path& log,
                   const std::string& file) {
    const dem::CompactionPlan& plan = t.dem.plan;
    const double L = s.dims.vesselRadius() + 4 * plan.maxRadius;
    dem::Liggghts lig(MPI_COMM_SELF, log);
    std::vector<std::string> c = preamble();
    c.push_back("read_restart " + (t.folder / "liggghts.restart").string());
    c.push_back("change_box all x final " + num(-L) + " " + num(L) + " y final " + num(-L) + " " + num(L) +
                " z final " + num(-4 * plan.maxRadius) + " " + num(top + 4 * plan.maxRadius) + " force units box");
    c.push_back("neighbor " + num(plan.minRadius) + " bin");
    c.push_back("neigh_modify delay 0");
    c.insert(c.end(), contactProperties.begin(), contactProperties.end());
    for (const auto& cmd : dem::BondNetwork::commands()) c.push_back(cmd); // takes the wetness back
    lig.commands(c);
    dem::BondNetwork none(t.dem.dem.bonds, MPI_COMM_SELF); // its fix's callback, no bonds: nothing moves
    none.attach(lig);
    const dem::Particles all = lig.gatherAll();
    double centre[3] = {0, 0, 0}, mass = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
        for (std::size_t k = 0; k < 3; ++k) centre[k] += all.mass[i] * all.x[3 * i + k];
        mass += all.mass[i];
    }
    for (double& v : centre) v /= mass;
    const double tilt = source.tilt * std::numbers::pi / 180;
    std::vector<double> placed(all.x.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        const double y = all.x[3 * i + 1] - centre[1], z = all.x[3 * i + 2] - centre[2];
        placed[3 * i] = all.x[3 * i] - centre[0] + source.position[0];
        placed[3 * i + 1] = std::cos(tilt) * y - std::sin(tilt) * z + source.position[1];
        placed[3 * i + 2] = std::sin(tilt) * y + std::cos(tilt) * z;
    }
    const double lift = liftOntoBowl(placed, all.radius, s.dims, 0.1 * plan.minRadius, file);
    // Moved in place (displace_atoms refuses a restart's per-atom data too; on one rank nothing
    // changes rank), at rest. (The unbonded contacts' tangential springs keep their direction: a
    // tilt turns them off by that angle.)
    auto& a = *lig.lammps().atom;
    for (std::size_t k = 0; k < all.size(); ++k) {
        const int i = a.map(all.tag[k]);
        for (std::size_t d = 0; d < 3; ++d) {
            a.x[i][d] = placed[3 * k + d] + (d == 2 ? lift : 0.0);
            a.v[i][d] = a.omega[i][d] = 0.0;
        }
    }
    lig.run(0, true); // the pair style takes its contact history back from the restart's per-atom data
    lig.execute("write_restart " + out.string());
}


// Where a paddle mesh points (rad, modulo π): the principal axis of its element centres in the
// x–y plane, ½ atan2(2 Σxy, Σ(x² − y²)) (collective over LIGGGHTS' ranks for `fixId`; from the
// TriangleMesh when given).
double paddleAzimuth(const TriangleMesh* mesh, dem::Liggghts* lig, const std::string& fixId, MPI_Comm comm) {
    double sums[2] = {0, 0}; // Σ 2xy, Σ (x² − y²)
    const auto add = [&](double x, double y) {
        sums[0] += 2 * x * y;
        sums[1] += x * x - y * y;
    };
    if (mesh) {
        for (const auto& t : mesh->triangles)
            add((t.v[0].x + t.v[1].x + t.v[2].x) / 3, (t.v[0].y + t.v[1].y + t.v[2].y) / 3);
    } else {
        auto& modify = *lig->lammps().modify;
        auto* fix = static_cast<LAMMPS_NS::FixMeshSurface*>(modify.fix[modify.find_fix(fixId.c_str())]);
        LAMMPS_NS::TriMesh* tri = fix->triMesh();
        for (int i = 0; i < tri->sizeLocal(); ++i) {
            double c[3];
            tri->center(i, c);
            add(c[0], c[1]);
        }
        MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, comm);
    }
    return 0.5 * std::atan2(sums[0], sums[1]);
}

// Radial position of particle i from the axis.
double radial(const dem::Particles& p, std::size_t i) { return std::hypot(p.x[3 * i], p.x[3 * i + 1]); }

// The heap's numbers (postProcessing/particles/<t>/particles.csv).
struct HeapStats {
    double meanHeight = 0, meanRadial = 0, radialSpread = 0, nearAxis = 0, meanSpeed = 0, maxSpeed = 0;
};
HeapStats heapStats(const dem::Particles& p) {
    HeapStats s;
    const double n = double(std::max<std::size_t>(1, p.size()));
    double sumR2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = radial(p, i);
        const double speed = std::hypot(p.v[3 * i], p.v[3 * i + 1], p.v[3 * i + 2]);
        s.meanHeight += p.x[3 * i + 2] / n;
        s.meanRadial += r / n;
        sumR2 += r * r / n;
        s.nearAxis += r < nearAxis ? 1.0 : 0.0;
        s.meanSpeed += speed / n;
        s.maxSpeed = std::max(s.maxSpeed, speed);
    }
    s.nearAxis /= n;
    s.radialSpread = std::sqrt(std::max(0.0, sumR2 - s.meanRadial * s.meanRadial));
    return s;
}

} // namespace

HeapRegion heapRegion(const HeapSource& h, const UspDimensions& dims) {
    HeapRegion r;
    // Centres within spreadRadius − r, from above the bowl at that radius, as high as a loose
    // fill of solid fraction 0.15 (insert/pack placed 57 of 60 at 0.25).
    r.radius = h.spreadRadius - 1.05 * h.radius;
    r.bottom = bowlHeight(dims, h.spreadRadius) + 1.1 * h.radius;
    const double height = double(h.count) * sphereVolume(h.radius) /
                          (0.15 * std::numbers::pi * std::pow(h.spreadRadius - h.radius, 2));
    r.top = r.bottom + std::max(4 * h.radius, height);
    return r;
}

void checkParticles(const DissolutionSettings& d, const UspDimensions& dims, const std::string& file) {
    const HeapSource& h = d.heap;
    const auto refuse = [&](const std::string& key, const std::string& what) {
        throw InputError(file + ": error: key '" + key + "': " + what);
    };
    if (h.spreadRadius > 0.5 * dims.vesselRadius())
        refuse("particles.heap.spreadRadius", exactText(h.spreadRadius) + " m is more than half the vessel's radius (" +
                                                  exactText(0.5 * dims.vesselRadius()) +
                                                  " m): the heap would lie on the bowl's flanks, not under the paddle");
    const HeapRegion r = heapRegion(h, dims);
    if (r.top + h.radius > dims.bladeClearance)
        refuse("particles.heap.count", std::to_string(h.count) + " particles fill the insertion cylinder up to " +
                                           exactText(r.top) + " m, above the blade's bottom edge (" +
                                           exactText(dims.bladeClearance) +
                                           " m): lower count or raise particles.heap.spreadRadius");
}

DemStepPlan demStepPlan(const DissolutionSettings& d, double latticeDt, double tipSpeed) {
    const double r = d.heap.radius, m = d.heap.density * sphereVolume(r);
    dem::ContactPair pair;
    pair.youngsModulus = d.contact.youngsModulus;
    pair.poissonRatio = d.contact.poissonRatio;
    pair.density = d.heap.density;
    pair.radius = r;
    // A particle struck by the blade's tip; particle–particle (r/2, m/2) lasts as long as
    // particle–wall (r, m) in the Hertz impact: the time goes as (m²/r)^(1/5).
    pair.impactVelocity = tipSpeed;
    pair.effectiveRadius = 0.5 * r;
    pair.effectiveMass = 0.5 * m;
    DemStepPlan plan;
    dem::ContactModel hertz;
    hertz.type = "hertz";
    plan.contact = dem::contactLaw("hertz").contactTime(hertz, pair);
    const double wanted = plan.contact.seconds / d.contact.stepsPerContact;
    plan.subSteps = std::max<long long>(d.demSubSteps, (long long)std::ceil(latticeDt / wanted * (1 - 1e-12)));
    plan.dt = latticeDt / double(plan.subSteps);
    return plan;
}

DemStepPlan tabletStepPlan(const DissolutionSettings& d, const CompactedTablet& t, double latticeDt) {
    DemStepPlan plan;
    plan.contact = t.dem.plan.contact;
    plan.subSteps = std::max<long long>(d.demSubSteps, (long long)std::ceil(latticeDt / t.dem.plan.timeStep * (1 - 1e-12)));
    plan.dt = latticeDt / double(plan.subSteps);
    return plan;
}

void runDissolveTablet(const Case& c, MPI_Comm comm, bool dryRun, bool requireDeveloped) {
    const flow::StageStart stageStart = flow::startStage(c, comm);
    const int rank = stageStart.rank, ranks = stageStart.ranks;
    const Control& control = stageStart.control;
    auto& o = Log::out();
    const Dict dissolutionDict = c.dictionary("dissolution");
    const DissolutionSettings d = readDissolutionSettings(dissolutionDict);
    dissolutionDict.checkUnknown();

    // The flow it starts from: a developed spinUpFlow folder at the case's rpm, or its own.
    const std::optional<io::TimeEntry> from = io::startTime(c.root(), control);
    if (!from)
        throw InputError(fs::absolute(c.root()).string() +
                         ": no time folder to start from: run spinUpFlow first (dissolveTablet adds particles to a "
                         "developed flow)");
    const io::TimeInfo info = io::readTimeInfo(from->folder);
    const std::string folderName = from->folder.filename().string();
    const bool continued = info.application == "dissolveTablet";
    if (!continued && info.application != "spinUpFlow" && info.application != "mapFields")
        throw InputError(from->folder.string() + "/time.yaml: written by " + info.application +
                         ", not spinUpFlow: dissolveTablet starts from a developed flow");
    const auto number = [&](const char* key) {
        if (!info.extra[key]) throw InputError(from->folder.string() + "/time.yaml: no " + std::string(key));
        return std::stod(info.extra[key].as<std::string>());
    };
    if (requireDeveloped && !continued && !info.extra["developed"].as<bool>(false))
        throw InputError(from->folder.string() +
                         ": the flow there is not developed (time.yaml developed: false): run spinUpFlow on until it "
                         "is (raise spinUp.endTime in system/control.yaml), then dissolveTablet");
    const int writtenRanks = info.extra["ranks"].as<int>();
    if (writtenRanks != ranks)
        throw InputError(from->folder.string() + " was written by " + std::to_string(writtenRanks) +
                         " ranks: run with numberOfRanks " + std::to_string(writtenRanks) +
                         " in system/decompose.yaml");
    std::vector<std::string> warnings;
    // A flow continued across an rpm change stays on its lattice (spinUpFlow's keptTimeStep).
    const flow::FlowSetup setup = flow::readFlowSetup(c, warnings, flow::keptTimeStep(info, false));
    for (const auto& w : warnings) Log::warning(w);
    const auto& u = setup.units;
    if (number("rpm") != setup.fluid.rpm)
        throw InputError(from->folder.string() + ": the flow there turns at " + exactText(number("rpm")) +
                         " rpm, system/fluid.yaml says " + exactText(setup.fluid.rpm) +
                         " rpm: spin the flow up at that speed first (spinUpFlow; mapFields to start from another "
                         "speed's flow)");
    if (std::abs(info.dt - u.dt) > 1e-12 * u.dt)
        throw InputError(from->folder.string() + ": written with dt = " + exactText(info.dt) +
                         " s, this case has " + exactText(u.dt) +
                         " s: keep fluid.yaml's resolution and latticeTipVelocity");
    if (requireDeveloped && setup.fluid.rampTime > 0 && info.time < setup.fluid.rampTime)
        throw InputError(from->folder.string() + ": the paddle is still ramping up (rampTime " +
                         exactText(setup.fluid.rampTime) + " s): run spinUpFlow on");

    const std::string dissolutionFile = c.system("dissolution").string();
    const bool fromTablet = d.source == "tablet";
    std::optional<CompactedTablet> tablet;
    if (fromTablet) tablet = findCompactedTablet(c, d.tablet, dissolutionFile);
    else checkParticles(d, setup.dims, dissolutionFile);
    const DemStepPlan plan = fromTablet ? tabletStepPlan(d, *tablet, u.dt) : demStepPlan(d, u.dt, u.tipSpeed);
    const HeapSource& h = d.heap;
    const bool resolvedMode = !fromTablet && resolved(d, 2 * h.radius, u.dx);
    const double flowStart = info.time;
    const double insertion = continued ? number("insertionTime") : flowStart;
    const double releaseStart = flowStart - insertion;
    double angle = number("paddleAngle");
    const double omega = flow::paddleOmega(setup.fluid, flowStart);
    o << std::setprecision(5) << "Flow: " << folderName << " (" << info.application << ", " << setup.fluid.rpm
      << " rpm), dx = " << u.dx * 1e3 << " mm, dt = " << u.dt << " s, " << setup.fluid.collision
      << (setup.fluid.les ? " + Smagorinsky" : "") << "\n";
    if (fromTablet)
        o << "Particles: the tablet of " << tablet->folder.string() << ": " << tablet->particles << " particles, "
          << tablet->diameter * 1e3 << " mm across (" << tablet->diameter / u.dx << " cells), " << tablet->height * 1e3
          << " mm thick, mapped as one body while its bonds hold (" << tablet->dem.dem.bonds.type
          << " bonds), set down at (" << d.tablet.position[0] * 1e3 << ", " << d.tablet.position[1] * 1e3
          << ") mm, tilted " << d.tablet.tilt << " deg\n"
          << "DEM: the compaction's contacts (" << tablet->dem.dem.contact.type << "), contact time "
          << plan.contact.seconds << " s; " << plan.subSteps << " steps of " << plan.dt << " s per lattice step\n";
    else
        o << "Particles: " << h.count << " spheres of d = " << 2e3 * h.radius << " mm (" << 2 * h.radius / u.dx
          << " cells), " << h.density << " kg/m^3: "
          << (resolvedMode ? "resolved (PSM)"
                           : "unresolved (" + d.drag + " drag over a kernel of half-width max(" +
                                     exactText(d.kernelHalfWidth) + ", d) cells)")
          << ", resolved from " << d.resolvedDiameter << " cells across\n"
          << "DEM: E = " << d.contact.youngsModulus << " Pa; " << plan.contact.branch << ", contact time "
          << plan.contact.seconds << " s; " << plan.subSteps << " steps of " << plan.dt << " s per lattice step ("
          << plan.contact.seconds / plan.dt << " per contact)\n";
    if (continued)
        o << "Continuing from time " << folderName << " (release time " << releaseStart << " s, particles inserted at "
          << insertion << " s of the flow)\n";
    else
        o << "Release at t = 0: the flow's time " << folderName << "\n";
    if (dryRun) {
        o << "\n-dry-run: nothing computed, nothing written\n";
        return;
    }

    // The flow.
    std::unique_ptr<flow::VesselFlow> flow = flow::makeVesselFlow(setup, comm);
    flow->readState(from->folder);
    flow->setSteps(info.step);

    // LIGGGHTS, its meshes and input in liggghts/.
    const fs::path work = c.root() / "liggghts";
    const std::string wallId = "S" + std::to_string(info.step);
    // LIGGGHTS' walls: the case's STLs, else the USP shapes coarsened and closed at the liquid
    // surface (64 facets around, 20 down the bowl: within 0.06 mm of the round wall). The
    // lattice's vessel (40k triangles to the rim) made LIGGGHTS' mesh neighbour lists most of a
    // DEM step.
    UspDimensions coarse = setup.dims;
    coarse.segments = 64;
    coarse.vesselHeight = setup.lattice.fillHeight;
    const fs::path ownVessel = c.constant("geometry/vessel.stl"), ownPaddle = c.constant("geometry/paddle.stl");
    const TriangleMesh vessel = fs::exists(ownVessel) ? setup.vessel : vesselMesh(coarse, 20);
    const TriangleMesh paddle = rotatedAboutAxis(fs::exists(ownPaddle) ? setup.paddle : paddleMesh(coarse), angle);
    double top = 0;
    for (const TriangleMesh* m : {&vessel, &paddle})
        for (const auto& t : m->triangles)
            for (const auto& v : t.v) top = std::max(top, v.z);
    if (rank == 0) {
        fs::create_directories(work);
        writeStl(work / "vessel.stl", vessel, StlFormat::ascii);
        writeStl(work / ("paddle" + wallId + ".stl"), paddle, StlFormat::ascii);
    }
    MPI_Barrier(comm);
    dem::Liggghts lig(comm, work / ("log.liggghts." + timeName(flowStart)));
    const fs::path restart = continued ? from->folder / "liggghts.restart" : fs::path();
    WallContact walls;
    std::unique_ptr<dem::BondNetwork> bonds;
    // The tablet's axis: tilted about x from the vertical.
    const double tilt = d.tablet.tilt * std::numbers::pi / 180;
    std::array<double, 3> tabletAxis{0, -std::sin(tilt), std::cos(tilt)};
    if (fromTablet) {
        const dem::ContactCommands contact =
            dem::contactCommands(tablet->dem.plan, tablet->dem.dem, tablet->dem.compression);
        walls = {tablet->dem.plan.dieWallType, contact.model, contact.settings};
        fs::path particlesFrom = restart;
        if (!continued) {
            particlesFrom = work / "tablet.restart";
            // On rank 0 alone; what it refuses, every rank refuses.
            std::string refused;
            bool input = false;
            if (rank == 0) try {
                    setDownTablet(*tablet, setup, d.tablet, top, contact.properties, particlesFrom,
                                  work / "log.liggghts.tablet", dissolutionFile);
                } catch (const InputError& e) {
                    refused = e.what();
                    input = true;
                } catch (const std::exception& e) {
                    refused = e.what();
                }
            int sizes[2] = {int(refused.size()), input};
            MPI_Bcast(sizes, 2, MPI_INT, 0, comm);
            refused.resize(std::size_t(sizes[0]));
            MPI_Bcast(refused.data(), sizes[0], MPI_CHAR, 0, comm);
            if (sizes[1]) throw InputError(refused);
            if (!refused.empty()) throw Error(refused);
        }
        lig.commands(tabletCommands(*tablet, plan.dt, particlesFrom, contact.properties));
        bonds = std::make_unique<dem::BondNetwork>(tablet->dem.dem.bonds, comm);
        bonds->attach(lig);
        bonds->read((continued ? from->folder : tablet->folder) / "bonds.state");
    } else {
        lig.commands(setupCommands(d, setup, plan, top, restart));
    }
    lig.commands(wallCommands(work, wallId, walls));
    coupling::FluidLoads loads;
    loads.attach(lig);
    loads.setBuoyancy(setup.fluid.density, {0, 0, -gravity});
    const std::string turn = "fix turn" + wallId + " all move/mesh mesh paddle" + wallId +
                             " rotate origin 0. 0. 0. axis 0. 0. 1. period " + num(2 * std::numbers::pi / omega);
    double releaseMean = 0; // mean distance from the axis at release
    // Settle in the still liquid: gravity less buoyancy against Stokes drag (the lattice is not
    // stepped: the flow's clock stands until release).
    // `speedNow`: the heap's fastest particle; the tablet's rigid motion |V| + |ω| R (its bonds
    // ring on at a few mm/s after it is set down, the body no longer moves).
    const auto settle = [&](double radius, double settledVelocity, double settleTime, const std::string& key,
                            const std::function<double()>& speedNow, const std::string& what) {
        const double stokes = 3 * std::numbers::pi * setup.fluid.density * setup.fluid.kinematicViscosity * 2 * radius;
        lig.execute("fix settleDrag all viscous " + num(stokes));
        const long long chunk = std::max<long long>(1, std::llround(0.01 / plan.dt));
        double settled = 0, speed = 0;
        do {
            lig.run(chunk);
            settled += double(chunk) * plan.dt;
            speed = speedNow();
        } while (speed > settledVelocity && settled < settleTime);
        lig.execute("unfix settleDrag");
        if (speed > settledVelocity)
            Log::warning("the " + std::string(fromTablet ? "tablet" : "heap") + " did not settle within " + key +
                         " = " + exactText(settleTime) + " s (" + what + " " + exactText(speed) +
                         " m/s): released as it is");
        return std::pair{settled, speed};
    };
    const auto rigidSpeed = [&] {
        const dem::Particles all = lig.gatherAll();
        double speed = 0;
        if (rank == 0) {
            coupling::BondedBody whole(all, std::vector<char>(all.size(), 1), tabletAxis);
            const coupling::Body b = whole.motion(all);
            speed = std::hypot(b.velocity[0], b.velocity[1], b.velocity[2]) +
                    std::hypot(b.spin[0], b.spin[1], b.spin[2]) * std::max(b.envelopeRadius, b.halfHeight);
        }
        MPI_Bcast(&speed, 1, MPI_DOUBLE, 0, comm);
        return speed;
    };
    if (continued) {
        if (fromTablet) {
            const YAML::Node a = info.extra["tabletAxis"];
            if (!a || a.size() != 3) throw InputError(from->folder.string() + "/time.yaml: no tabletAxis");
            for (std::size_t k = 0; k < 3; ++k) tabletAxis[k] = std::stod(a[k].as<std::string>());
        }
        lig.commands({turn});
        lig.screenOn(true);
        lig.run(0, true);
        lig.screenOn(false);
        const dem::Particles all = lig.gather();
        int same = 1;
        if (rank == 0) same = dem::particleHash(all) == info.extra["particleHash"].as<std::string>("");
        MPI_Bcast(&same, 1, MPI_INT, 0, comm);
        if (!same)
            throw Error("the LIGGGHTS restart of " + folderName + " does not give the particle state written there");
        releaseMean = number("releaseMeanRadius");
        o << "Particle state identical to the one written (" << lig.particleCount() << " particles)\n";
    } else if (fromTablet) {
        // Set down at rest (setDownTablet); its bonds take the state they are in as their rest
        // state (as after ejection), then it settles.
        lig.screenOn(true);
        lig.run(0, true);
        lig.screenOn(false);
        bonds->relax(lig.gatherAll());
        const auto [settled, speed] = settle(tablet->dem.plan.minRadius, d.tablet.settledVelocity,
                                             d.tablet.settleTime, "particles.tablet.settleTime", rigidSpeed,
                                             "its rigid motion");
        bonds->gatherState();
        const dem::Particles all = lig.gatherAll();
        const HeapStats st = heapStats(all);
        releaseMean = st.meanRadial;
        double lowest = 1e300;
        for (std::size_t i = 0; i < all.size(); ++i) lowest = std::min(lowest, all.x[3 * i + 2] - all.radius[i]);
        o << "Tablet set down and settled in " << settled << " s of DEM time: centre height " << st.meanHeight * 1e3
          << " mm, lowest surface " << lowest * 1e3 << " mm, " << bonds->counts().intact << " bonds intact ("
          << bonds->counts().broken << " broken); moving at " << speed << " m/s as a body, its fastest particle at "
          << lig.maxSpeed() << " m/s\n";
        lig.commands({turn});
        lig.run(0, true);
    } else {
        lig.screenOn(true);
        lig.run(1, true);
        lig.screenOn(false);
        if (lig.particleCount() != h.count)
            throw InputError(dissolutionFile + ": particles.heap.count " + std::to_string(h.count) +
                             ": LIGGGHTS inserted " + std::to_string(lig.particleCount()) + " of " +
                             std::to_string(h.count) + " particles: raise particles.heap.spreadRadius or lower count");
        const auto [settled, speed] = settle(h.radius, h.settledVelocity, h.settleTime, "particles.heap.settleTime",
                                             [&] { return lig.maxSpeed(); }, "fastest particle");
        const dem::Particles all = lig.gatherAll();
        const HeapStats s = heapStats(all);
        releaseMean = s.meanRadial;
        o << "Heap settled in " << settled << " s of DEM time: mean height " << s.meanHeight * 1e3
          << " mm, mean distance from the axis " << s.meanRadial * 1e3 << " mm (spread " << s.radialSpread * 1e3
          << " mm), " << 100 * s.nearAxis << " % within " << nearAxis * 1e3 << " mm; fastest " << speed << " m/s\n";
        lig.commands({turn});
        lig.run(0, true); // a moving mesh needs LIGGGHTS' set-up before its first step
    }
    // The tablet as the fluid sees it: one body of the largest set of particles its intact bonds
    // join; the others (loose, or broken off later) are coupled one by one.
    std::unique_ptr<coupling::BondedBody> body;
    long long brokenSeen = -1;
    const auto formBody = [&](const dem::Particles& all, double release) {
        bonds->gatherState();
        const long long broken = bonds->counts().broken;
        if (broken == brokenSeen) return;
        const bool first = brokenSeen < 0;
        brokenSeen = broken;
        const std::vector<std::int32_t> cluster = bonds->largestCluster(all.tag);
        if (!first && body && cluster.size() == body->members()) return;
        std::vector<char> member(all.size(), 0);
        for (std::size_t i = 0; i < all.size(); ++i)
            member[i] = std::binary_search(cluster.begin(), cluster.end(), all.tag[i]);
        if (body) tabletAxis = body->motion(all).axis;
        body.reset();
        if (cluster.size() >= 2) body = std::make_unique<coupling::BondedBody>(all, member, tabletAxis);
        o << "t = " << release << " s: " << broken << " bonds broken; the tablet's body holds " << cluster.size()
          << " of " << all.size() << " particles";
        if (body)
            o << ", envelope " << 2e3 * body->envelopeRadius() << " mm across (" << 2 * body->envelopeRadius() / u.dx
              << " cells), " << body->envelopeHeight() * 1e3 << " mm thick";
        o << "\n";
    };
    // The paddle LIGGGHTS turns must stand where the lattice's does: checked at every write.
    const TriangleMesh unturned = fs::exists(ownPaddle) ? setup.paddle : paddleMesh(coarse);
    const auto checkPaddle = [&](double at) {
        const TriangleMesh there = rotatedAboutAxis(unturned, at);
        const double off = std::remainder(paddleAzimuth(nullptr, &lig, "paddle" + wallId, comm) -
                                              paddleAzimuth(&there, nullptr, {}, comm), std::numbers::pi);
        if (std::abs(off) > 1e-6)
            throw Error("LIGGGHTS' paddle stands " + exactText(off) + " rad from the lattice's at angle " +
                        exactText(at) + " rad: the DEM and the flow have parted (a bug; please report it)");
    };
    checkPaddle(angle);
    if (rank == 0) {
        std::ofstream in(work / ("in.dissolveTablet." + timeName(flowStart)));
        in << lig.script();
    }

    // postProcessing/particles/<start>/: a row every sampleInterval, the radial histogram at each write.
    std::unique_ptr<io::CsvWriter> csv, histogram;
    if (rank == 0) {
        const fs::path dir = c.postProcessing("particles") / timeName(flowStart);
        fs::create_directories(dir);
        csv = std::make_unique<io::CsvWriter>(
            dir / "particles.csv",
            std::vector<std::string>{"time [s]", "releaseTime [s]", "particles [-]", "resolved [-]", "unresolved [-]",
                                     "meanHeight [m]", "meanRadialPosition [m]", "radialSpread [m]",
                                     "meanRadialChange [m]", "fractionNearAxis [-]", "meanSpeed [m/s]",
                                     "maxSpeed [m/s]", "fluidForceZ [N]"},
            io::CsvWriter::Mode::overwrite);
        histogram = std::make_unique<io::CsvWriter>(dir / "radialHistogram.csv",
                                                    std::vector<std::string>{"time [s]", "releaseTime [s]", "rInner [m]",
                                                                             "rOuter [m]", "count [-]",
                                                                             "perArea [1/m2]"},
                                                    io::CsvWriter::Mode::overwrite);
    }
    io::PvdCollection pvd = io::PvdCollection::loadOrCreate(c.root() / "dissolveTablet.pvd");
    if (rank == 0) pvd.dropAfter(flowStart);

    coupling::InnerInertia inner;
    std::vector<flow::FlowParticle> inFlow;
    std::vector<std::array<double, 3>> forces, torques;
    std::vector<bool> isResolved;
    std::vector<flow::FlowBody> bodies;
    bool freshRelease = !continued;
    double fluidForceZ = 0;
    long long resolvedCount = -1;
    // Wall time of the coupled step's parts (s): lattice, particle mapping, DEM, exchange.
    double tFlow = 0, tMap = 0, tDem = 0, tExchange = 0;
    using Clock = std::chrono::steady_clock;
    const auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };

    StageControl stage = control.dissolution;
    TimeLoop loop(releaseStart, info.step, u.dt, stage, control, flow->cells());
    double nextSample = releaseStart;
    const auto sampleRow = [&](double release) {
        const dem::Particles all = lig.gatherAll();
        if (rank != 0) return;
        const HeapStats s = heapStats(all);
        const double nRes = double(std::count(isResolved.begin(), isResolved.end(), true));
        csv->row({insertion + release, release, double(all.size()), nRes, double(all.size()) - nRes, s.meanHeight,
                  s.meanRadial, s.radialSpread, s.meanRadial - releaseMean, s.nearAxis, s.meanSpeed, s.maxSpeed,
                  fluidForceZ});
    };
    while (loop.run()) {
        const double release = loop.time();
        auto t0 = Clock::now();
        const dem::Particles all = lig.gatherAll();
        const std::size_t n = all.size();
        if (bonds) formBody(all, release);
        inFlow.resize(n);
        isResolved.resize(n);
        long long nowResolved = 0;
        for (std::size_t i = 0; i < n; ++i) {
            flow::FlowParticle& p = inFlow[i];
            for (int a = 0; a < 3; ++a) {
                p.centre[std::size_t(a)] = all.x[3 * i + std::size_t(a)];
                p.velocity[std::size_t(a)] = all.v[3 * i + std::size_t(a)];
                p.spin[std::size_t(a)] = all.omega[3 * i + std::size_t(a)];
            }
            p.radius = all.radius[i];
            p.body = body && body->isMember(all.tag[i]) ? 0 : -1;
            p.resolved = isResolved[i] = p.body >= 0 || resolved(d, 2 * p.radius, u.dx);
            nowResolved += p.resolved;
        }
        bodies.clear();
        if (body) {
            bodies.push_back(body->motion(all));
            tabletAxis = bodies[0].axis;
        }
        if (nowResolved != resolvedCount) {
            o << "t = " << release << " s: " << nowResolved << " particles resolved, " << n - std::size_t(nowResolved)
              << " unresolved\n";
            resolvedCount = nowResolved;
        }
        tExchange += since(t0);
        t0 = Clock::now();
        flow->setParticles(inFlow, d.kernelHalfWidth, bodies);
        tMap += since(t0);
        t0 = Clock::now();
        flow->step(angle, omega);
        angle += omega * u.dt;
        tFlow += since(t0);
        t0 = Clock::now();
        std::vector<flow::FlowParticleLoad> fluid = flow->particleLoads();
        if (freshRelease) {
            // The liquid that stood where resolved particles and the body were laid over the flow
            // is stopped in this first step; that momentum is the laying's, not the liquid's push
            // (for the 1 mm tablet at 50 rpm 0.021 N upward, more than its weight in the liquid).
            double dropped = 0;
            bool any = false;
            for (std::size_t i = 0; i < fluid.size(); ++i)
                if (i >= n || isResolved[i]) {
                    dropped += fluid[i].force[2];
                    fluid[i] = {};
                    any = true;
                }
            if (any)
                o << "t = " << release << " s: the first step's exchange with the resolved particles and bodies ("
                  << dropped << " N upward), the liquid that stood where they were laid, is not given to them\n";
            freshRelease = false;
        }
        forces.resize(n);
        torques.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            forces[i] = fluid[i].force;
            torques[i] = fluid[i].torque;
        }
        // The liquid carried inside: per free resolved sphere, and for the body as a whole.
        std::vector<bool> ownInertia = isResolved;
        for (std::size_t i = 0; i < n; ++i) ownInertia[i] = ownInertia[i] && inFlow[i].body < 0;
        inner.correct(all, setup.fluid.density, u.dt, forces, torques, &ownInertia);
        if (body) {
            std::array<double, 3> F = fluid.at(n).force, T = fluid.at(n).torque;
            body->innerInertia(setup.fluid.density, u.dt, F, T);
            body->shareOut(F, T, all, forces);
        }
        fluidForceZ = 0;
        for (std::size_t i = 0; i < n; ++i) fluidForceZ += forces[i][2];
        loads.set(all.tag, forces, torques);
        tExchange += since(t0);
        t0 = Clock::now();
        lig.run(plan.subSteps);
        tDem += since(t0);

        if (release + 0.5 * u.dt >= nextSample) {
            sampleRow(release);
            nextSample += control.particleSampleInterval;
        }
        if (!loop.writeNow()) continue;
        checkPaddle(angle);
        io::TimeInfo written;
        written.time = insertion + release;
        written.step = loop.step();
        written.application = "dissolveTablet";
        written.input = folderName;
        written.extra["developed"] = info.extra["developed"].as<bool>(false); // the flow's, as it started (-anyFlow: maybe not)
        written.extra["releaseTime"] = exactText(release);
        written.extra["insertionTime"] = exactText(insertion);
        written.extra["releaseMeanRadius"] = exactText(releaseMean);
        written.extra["demTimeStep"] = exactText(plan.dt);
        written.extra["demSubSteps"] = plan.subSteps;
        dem::Particles now; // as written (complete on rank 0)
        const fs::path done = flow::writeFlowTime(
            c, setup, *flow, pvd, written, angle, comm, [&](const fs::path& folder, YAML::Node& extra) {
                lig.execute("write_restart " + (folder / "liggghts.restart").string());
                if (bonds) {
                    bonds->gatherState();
                    bonds->write(folder / "bonds.state");
                }
                now = lig.gather();
                if (rank == 0) {
                    std::vector<double> radius = now.radius, force(3 * now.size(), 0.0);
                    std::vector<std::int32_t> mode(now.size(), 0);
                    // The fluid's load of the last step, by tag (gatherAll's order is by tag too).
                    for (std::size_t i = 0; i < now.size() && i < n; ++i) {
                        for (int a = 0; a < 3; ++a) force[3 * i + std::size_t(a)] = forces[i][std::size_t(a)];
                        mode[i] = inFlow[i].body >= 0 ? 2 : isResolved[i] ? 1 : 0;
                    }
                    const std::vector<io::PointArray> arrays{
                        {"radius [m]", 1, std::span<const double>(radius)},
                        {"type [-]", 1, std::span<const std::int32_t>(now.type)},
                        {"id [-]", 1, std::span<const std::int32_t>(now.tag)},
                        {"velocity [m/s]", 3, std::span<const double>(now.v)},
                        {"fluidForce [N]", 3, std::span<const double>(force)},
                        {"coupling [-]", 1, std::span<const std::int32_t>(mode)}}; // 0 unresolved, 1 resolved, 2 in the body
                    io::writeParticles(folder / "particles.vtp", now.x, arrays);
                    extra["particleHash"] = dem::particleHash(now);
                    extra["particles"] = (long long)now.size();
                    if (bonds) {
                        for (double a : tabletAxis) extra["tabletAxis"].push_back(exactText(a));
                        extra["bondsIntact"] = bonds->counts().intact;
                        extra["bondsBroken"] = bonds->counts().broken;
                    }
                }
                if (bonds) return std::vector<std::string>{"liggghts.restart", "bonds.state"};
                return std::vector<std::string>{"liggghts.restart"};
            });
        if (rank == 0) {
            pvd.add(insertion + release, done / "particles.vtp", 2);
            std::vector<double> count(std::size_t(std::ceil(setup.dims.vesselRadius() / histogramBin)), 0.0);
            for (std::size_t i = 0; i < now.size(); ++i)
                count[std::min(count.size() - 1, std::size_t(radial(now, i) / histogramBin))] += 1;
            for (std::size_t b = 0; b < count.size(); ++b) {
                const double r0 = double(b) * histogramBin, r1 = r0 + histogramBin;
                histogram->row({insertion + release, release, r0, r1, count[b],
                                count[b] / (std::numbers::pi * (r1 * r1 - r0 * r0))});
            }
            const HeapStats s = heapStats(now);
            o << "Release time " << release << " s: mean height " << s.meanHeight * 1e3 << " mm, distance from the axis "
              << s.meanRadial * 1e3 << " mm (spread " << s.radialSpread * 1e3 << " mm, change "
              << (s.meanRadial - releaseMean) * 1e3 << " mm), " << 100 * s.nearAxis << " % within "
              << nearAxis * 1e3 << " mm\n";
        }
    }
    const double total = tFlow + tMap + tDem + tExchange;
    o << "Coupled steps: " << loop.step() - info.step << ", wall time " << total << " s: lattice "
      << 100 * tFlow / std::max(total, 1e-300) << " %, particle mapping " << 100 * tMap / std::max(total, 1e-300)
      << " %, DEM " << 100 * tDem / std::max(total, 1e-300) << " %, exchange " << 100 * tExchange / std::max(total, 1e-300)
      << " %\n";
}

} // namespace tabletsim::dissolution
