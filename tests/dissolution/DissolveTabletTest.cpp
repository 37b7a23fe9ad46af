// The coupled run's plan from dissolution.yaml: the DEM step within a lattice step, the heap's
// insertion region, and what checkParticles refuses.
#include "dissolution/DissolveTablet.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <iterator>

using namespace tabletsim;
using namespace tabletsim::dissolution;

namespace {

// dissolution.yaml of `text` over the defaults in etc/.
DissolutionSettings settings(const std::string& text = "format: 1\n") {
    std::ifstream in(std::string(TABLETSIM_SOURCE_DIR) + "/etc/dissolution.yaml");
    const std::string defaults((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return readDissolutionSettings(Dict::parse(text, "dissolution.yaml", defaults, "etc/dissolution.yaml"));
}

} // namespace

TEST(DemStepPlan, ResolvesTheContactAndFillsTheLatticeStep) {
    const DissolutionSettings d = settings();
    const double latticeDt = 2.5636e-4, tip = 0.39;
    const DemStepPlan p = demStepPlan(d, latticeDt, tip);
    // The Rayleigh time of r = 0.5 mm at the seed's E, ν, ρ (Table 2.1):
    // π r √(ρ/G) / (0.1631 ν + 0.8766), G = E / (2 (1 + ν)).
    const double G = 6.13e6 / (2 * 1.225), rayleigh = M_PI * 0.5e-3 * std::sqrt(1100 / G) / (0.1631 * 0.225 + 0.8766);
    EXPECT_NEAR(p.contact.seconds, rayleigh, 1e-9 * rayleigh);
    EXPECT_LE(p.dt, p.contact.seconds / d.contact.stepsPerContact * (1 + 1e-12));
    EXPECT_GT(p.dt, p.contact.seconds / d.contact.stepsPerContact * 0.9) << "no more sub-steps than it needs";
    EXPECT_NEAR(p.dt * double(p.subSteps), latticeDt, 1e-15) << "the sub-steps fill the lattice step exactly";
    // A lattice step shorter than the contact's step still gets demSubSteps (the impulse within it).
    const DemStepPlan short_ = demStepPlan(d, 1e-6, tip);
    EXPECT_EQ(short_.subSteps, d.demSubSteps);
}

TEST(HeapRegion, SitsAboveTheBowlUnderTheBlade) {
    const DissolutionSettings d = settings();
    UspDimensions dims;
    const HeapRegion r = heapRegion(d.heap, dims);
    const double R = dims.vesselRadius(), bowl = R - std::sqrt(R * R - d.heap.spreadRadius * d.heap.spreadRadius);
    EXPECT_GT(r.bottom, bowl + d.heap.radius) << "insertion below the bowl's surface at the cylinder's rim";
    EXPECT_LT(r.top + d.heap.radius, dims.bladeClearance);
    EXPECT_LT(r.radius + d.heap.radius, d.heap.spreadRadius + 1e-12);
    // Room for the count at a loose solid fraction of 0.15.
    const double volume = M_PI * std::pow(d.heap.spreadRadius - d.heap.radius, 2) * (r.top - r.bottom);
    EXPECT_NEAR(d.heap.count * 4.0 / 3.0 * M_PI * std::pow(d.heap.radius, 3) / volume, 0.15, 1e-9);
}

TEST(CheckParticles, RefusesWhatTheCoupledRunCannotTake) {
    UspDimensions dims;
    EXPECT_NO_THROW(checkParticles(settings(), dims, "dissolution.yaml"));
    const auto refused = [&](const std::string& text, const std::string& key) {
        try {
            checkParticles(settings(text), dims, "dissolution.yaml");
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
            return true;
        }
        return false;
    };
    EXPECT_TRUE(refused("format: 1\nparticles:\n  heap:\n    spreadRadius: 0.03\n", "particles.heap.spreadRadius"));
    EXPECT_TRUE(refused("format: 1\nparticles:\n  heap:\n    count: 3000\n", "particles.heap.count"))
        << "3000 spheres fill the 8 mm cylinder past the blade";
    // d = 7 cells, unresolved under resolvedDiameter 8: its kernel widens to its diameter
    // (UnresolvedCoupling.h), so it is fine; and resolved (resolvedDiameter 6) as well.
    EXPECT_FALSE(refused("format: 1\nparticles:\n  heap:\n    radius: 3.5e-3\n    count: 2\n    spreadRadius: 0.012\n", ""));
    EXPECT_FALSE(refused("format: 1\ncoupling:\n  resolvedDiameter: 6\nparticles:\n  heap:\n    radius: 3.5e-3\n"
                         "    count: 2\n    spreadRadius: 0.012\n", ""));
}

TEST(TabletSource, SettingsNeedTheCompactionCaseAndKeepTheHeapsAside) {
    const DissolutionSettings d = settings("format: 1\nparticles:\n  source: tablet\n  tablet:\n    case: ../pureApi\n"
                                           "    tilt: 30\n  heap:\n    count: 5\n");
    EXPECT_EQ(d.source, "tablet");
    EXPECT_EQ(d.tablet.compactionCase, "../pureApi");
    EXPECT_EQ(d.tablet.tilt, 30);
    EXPECT_EQ(d.tablet.position[0], 0);
    EXPECT_GT(d.tablet.settleTime, 0);
    const auto message = [&](const std::string& text) {
        try {
            settings(text);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("format: 1\nparticles:\n  source: tablet\n").find("particles.tablet.case"), std::string::npos);
    EXPECT_NE(message("format: 1\nparticles:\n  source: tablets\n").find("heap"), std::string::npos)
        << "the choices are named";
    EXPECT_NE(message("format: 1\nparticles:\n  source: tablet\n  tablet:\n    case: a\n    tilt: 120\n").find("tilt"),
              std::string::npos);
}

// A flat disc of spheres set down on the bowl: its rim particles touch the spherical bottom with
// the gap to spare, its centre stands above the bowl's lowest point by the sag at the rim.
TEST(TabletSource, LiftOntoBowlRestsTheRimOnTheSphericalBottom) {
    UspDimensions dims;
    const double R = dims.vesselRadius(), r = 2e-4, rim = 5e-3, gap = 1e-5;
    std::vector<double> x, radius;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            const double px = -rim + i * rim / 5, py = -rim + j * rim / 5;
            if (std::hypot(px, py) > rim + 1e-12) continue;
            x.insert(x.end(), {px, py, 0.03});
            radius.push_back(r);
        }
    const double lift = liftOntoBowl(x, radius, dims, gap, "dissolution.yaml");
    // The rim particle at rho = 5 mm: its centre within R − r of (0, 0, R).
    const double expected = R - std::sqrt((R - r) * (R - r) - rim * rim) + gap - 0.03;
    EXPECT_NEAR(lift, expected, 1e-12);
    EXPECT_GT(0.03 + lift - r, R - std::sqrt(R * R - rim * rim) - 1e-12) << "no particle below the bowl";
    // As wide as the vessel, or stood on edge up to the blade: refused, naming the key.
    for (double scale : {9.9, 1.0}) {
        std::vector<double> y = x;
        for (std::size_t i = 0; i < radius.size(); ++i) {
            y[3 * i] *= scale;
            if (scale == 1.0) y[3 * i + 2] = 0.03 + 5 * y[3 * i + 1]; // tilted steeply: 50 mm high
        }
        try {
            liftOntoBowl(y, radius, dims, gap, "dissolution.yaml");
            ADD_FAILURE() << "accepted at scale " << scale;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("particles.tablet"), std::string::npos) << e.what();
        }
    }
}

TEST(TabletSource, BadHandOffsAreRefusedNamingWhatToRun) {
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / ("tabletSource" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "vessel/system");
    const Case vessel(root / "vessel");
    TabletSource t;
    const auto message = [&] {
        try {
            findCompactedTablet(vessel, t, "system/dissolution.yaml");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    t.compactionCase = "../press";
    EXPECT_NE(message().find("not a case directory"), std::string::npos) << message();
    fs::create_directories(root / "press/system");
    EXPECT_NE(message().find("run compactTablet there first"), std::string::npos) << message();
    // A compaction stopped before ejection.
    fs::create_directories(root / "press/compaction/0.05");
    std::ofstream(root / "press/compaction/0.05/time.yaml")
        << "format: 1\ntime: 0.05\nname: \"0.05\"\nstep: 10\ndt: 1e-6\napplication: compactTablet\ninput: none\n"
           "version: 0.1.0\ngitRevision: none\nwritten: 2026-12-18T00:00:00Z\nfiles: []\nstate:\n  stage: hold\n";
    EXPECT_NE(message().find("not an ejected tablet"), std::string::npos) << message();
    fs::remove_all(root);
}
