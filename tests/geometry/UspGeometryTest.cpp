// USP <711> vessel and paddle: dimensions from geometry.yaml, closed meshes, and the
// acceptance test that the voxelised liquid volume matches the analytic one.
#include "geometry/UspGeometry.h"

#include "core/Dict.h"
#include "core/Error.h"
#include "geometry/Voxelise.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <numeric>

using namespace tabletsim;

namespace {

constexpr double pi = std::numbers::pi;

std::string defaultsText() {
    return test::readFile(std::string(TABLETSIM_SOURCE_DIR) + "/etc/geometry.yaml");
}

UspDimensions readDims(const std::string& user, std::vector<std::string>& warnings) {
    const Dict d = Dict::parse("format: 1\n" + user, "system/geometry.yaml", defaultsText(), "etc/geometry.yaml");
    return readUspDimensions(d, warnings);
}

std::string inputErrorOf(const std::string& user) {
    std::vector<std::string> warnings;
    try {
        readDims(user, warnings);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for: " << user;
    return {};
}

} // namespace

TEST(UspGeometry, DefaultsAreUspNominalWithoutWarnings) {
    ASSERT_FALSE(defaultsText().empty()) << "etc/geometry.yaml missing";
    std::vector<std::string> warnings;
    const UspDimensions d = readDims("", warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    const UspDimensions nominal;
    EXPECT_DOUBLE_EQ(d.vesselDiameter, nominal.vesselDiameter);
    EXPECT_DOUBLE_EQ(d.topChord, nominal.topChord);
    EXPECT_DOUBLE_EQ(d.bladeClearance, nominal.bladeClearance);
    EXPECT_EQ(d.segments, nominal.segments);
    EXPECT_NEAR(d.punchDiameter(), 0.010 - 4e-5, 1e-15);
    EXPECT_NEAR(d.bladeSideLength(), 0.0015, 1e-4); // USP numbers: about 1.5 mm of vertical side
}

TEST(UspGeometry, OutOfToleranceGivesAWarningNamingTheKey) {
    std::vector<std::string> warnings;
    readDims("vessel: {diameter: 0.110}\npaddle: {bladeThickness: 0.0055}\n", warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("vessel.diameter = 0.11 m is outside the USP <711> range 0.098–0.106 m"),
              std::string::npos)
        << warnings[0];
    EXPECT_NE(warnings[0].find("system/geometry.yaml:2:"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("paddle.bladeThickness"), std::string::npos) << warnings[1];
}

TEST(UspGeometry, ImpossibleDimensionsAreInputErrors) {
    std::string msg = inputErrorOf("paddle: {bladeHeight: 0.015}\n");
    EXPECT_NE(msg.find("paddle.bladeHeight"), std::string::npos) << msg;
    EXPECT_NE(msg.find("arcRadius"), std::string::npos) << msg;
    msg = inputErrorOf("vessel: {fillVolume: 2.0e-3}\n");
    EXPECT_NE(msg.find("vessel.fillVolume"), std::string::npos) << msg;
    msg = inputErrorOf("vessel: {fillVolume: 1.0e-4}\n"); // blade above the liquid
    EXPECT_NE(msg.find("liquid surface"), std::string::npos) << msg;
    msg = inputErrorOf("paddle: {bladeClearance: 0.002}\n"); // blade corners in the hemisphere wall
    EXPECT_NE(msg.find("does not fit"), std::string::npos) << msg;
    msg = inputErrorOf("paddle: {topChord: 0.03}\n");
    EXPECT_NE(msg.find("paddle.bottomChord"), std::string::npos) << msg;
    msg = inputErrorOf("vessel: {diameter: -0.1}\n");
    EXPECT_NE(msg.find("vessel.diameter"), std::string::npos) << msg;
    msg = inputErrorOf("vessel: {diameters: 0.1}\n");
    EXPECT_NE(msg.find("diameters"), std::string::npos) << msg;
}

TEST(UspGeometry, FillHeight) {
    UspDimensions d;
    const double h = fillHeight(d);
    EXPECT_NEAR(liquidVolume(d, h), 9e-4, 1e-15);
    EXPECT_NEAR(h, 0.05 + (9e-4 - 2.0 / 3.0 * pi * 0.05 * 0.05 * 0.05) / (pi * 0.05 * 0.05), 1e-12);
    d.fillVolume = 1e-4; // below the hemisphere's top: spherical cap
    const double cap = fillHeight(d);
    EXPECT_LT(cap, d.vesselRadius());
    EXPECT_NEAR(pi * cap * cap * (3 * 0.05 - cap) / 3, 1e-4, 1e-16);
    d.fillVolume = 1.0;
    EXPECT_THROW(fillHeight(d), InputError);
}

TEST(UspGeometry, VesselIsClosedWithFacetVolumeErrorBelow1e4) {
    const UspDimensions d;
    const TriangleMesh vessel = vesselMesh(d);
    EXPECT_NO_THROW(checkClosed(vessel, "vessel"));
    const double error = closedVolume(vessel) / liquidVolume(d, d.vesselHeight) - 1;
    std::cout << "vessel facet volume error " << error << "\n";
    EXPECT_LT(std::abs(error), 1e-4);
    const Bounds b = vessel.bounds();
    EXPECT_NEAR(b.min.z, 0.0, 1e-15);
    EXPECT_NEAR(b.max.z, d.vesselHeight, 1e-15);
    // Coarse facets keep the volume too (area-preserving radius).
    UspDimensions coarse;
    coarse.segments = 32;
    EXPECT_LT(std::abs(closedVolume(vesselMesh(coarse)) / liquidVolume(d, d.vesselHeight) - 1), 1e-4);
}

// Acceptance: the liquid of the voxelised vessel up to the 900 mL fill height, 1 mm cells,
// lattice offset from the geometry by a non-round fraction of a cell.
TEST(UspGeometry, VoxelisedVesselHoldsTheFillVolume) {
    const UspDimensions d;
    const double dx = 1e-3, R = d.vesselRadius(), h = fillHeight(d);
    const int nxy = int(std::ceil(2 * R / dx)) + 6;
    const LatticeBox box{{-R - 3 * dx + 0.37 * dx, -R - 3 * dx + 0.61 * dx, -2 * dx + 0.13 * dx},
                         dx,
                         {nxy, nxy, int(std::ceil(h / dx)) + 4}};
    const auto start = std::chrono::steady_clock::now();
    const auto fraction = insideFraction(vesselMesh(d), box, 4, h);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double volume = std::accumulate(fraction.begin(), fraction.end(), 0.0) * dx * dx * dx;
    const double error = volume / liquidVolume(d, h) - 1;
    std::cout << "vessel at 1 mm, fill height " << h << " m: voxel volume " << volume << " m³, analytic "
              << liquidVolume(d, h) << " m³, relative error " << error << " (" << box.cells() << " cells, " << seconds
              << " s)\n";
    EXPECT_LT(std::abs(error), 5e-3);
}

TEST(UspGeometry, PaddleShellsAreClosedAndVoxeliseToTheirUnion) {
    const UspDimensions d;
    const TriangleMesh paddle = paddleMesh(d, 0.3);
    EXPECT_NO_THROW(checkClosed(paddle, "paddle"));
    const double exact = paddleVolume(d);
    // The analytic blade area lies between the trapezoid of the chords and the rectangle of the
    // top chord, and matches the faceted front face (normal −y before rotation).
    const double area = bladeArea(d);
    EXPECT_GT(area, 0.5 * (d.topChord + d.bottomChord) * d.bladeHeight);
    EXPECT_LT(area, d.topChord * d.bladeHeight);
    double front = 0;
    for (const Triangle& t : paddleMesh(d).triangles)
        if (t.normal.y < -0.999999 && t.v[0].y < 0) front += 0.5 * norm(cross(t.v[1] - t.v[0], t.v[2] - t.v[0]));
    EXPECT_NEAR(front / area, 1.0, 1e-4);
    const double dx = 0.5e-3;
    const Bounds b = paddle.bounds();
    const LatticeBox box{
        {b.min.x - 2.3 * dx, b.min.y - 2.7 * dx, b.min.z - 1.1 * dx},
        dx,
        {int((b.max.x - b.min.x) / dx) + 6, int((b.max.y - b.min.y) / dx) + 6, int((b.max.z - b.min.z) / dx) + 4}};
    const auto fraction = insideFraction(paddle, box);
    const double volume = std::accumulate(fraction.begin(), fraction.end(), 0.0) * dx * dx * dx;
    const double error = volume / exact - 1;
    std::cout << "paddle (blade + shaft − overlap) analytic " << exact << " m³, voxelised " << volume
              << " m³, relative error " << error << "\n";
    EXPECT_LT(std::abs(error), 1e-2);
    // Overlapping shells: the sum of the two shells' volumes exceeds the union by the overlap.
    EXPECT_GT(closedVolume(paddle), exact);
}

TEST(UspGeometry, DieAndPunch) {
    const UspDimensions d;
    const TriangleMesh die = dieMesh(d), punch = punchMesh(d);
    ASSERT_FALSE(die.triangles.empty());
    ASSERT_FALSE(punch.triangles.empty());
    for (const Triangle& t : die.triangles) {
        const Vec3 c = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
        EXPECT_LT(t.normal.x * c.x + t.normal.y * c.y, 0.0); // towards the axis
        EXPECT_NEAR(t.normal.z, 0.0, 1e-12);
    }
    const Bounds db = die.bounds();
    EXPECT_NEAR(db.min.z, 0.0, 1e-15);
    EXPECT_NEAR(db.max.z, d.dieHeight, 1e-15);
    double area = 0;
    for (const Triangle& t : punch.triangles) {
        EXPECT_NEAR(t.normal.z, -1.0, 1e-12);
        area += 0.5 * norm(cross(t.v[1] - t.v[0], t.v[2] - t.v[0]));
    }
    EXPECT_NEAR(area, pi * 0.25 * d.punchDiameter() * d.punchDiameter(), 1e-12);
    EXPECT_LT(punch.bounds().max.x, 0.5 * d.dieDiameter);
}

TEST(UspGeometry, VesselSurvivesABinaryStlRoundTrip) {
    // Single precision keeps shared vertices identical, so the file is still closed.
    const test::TempDir dir;
    const UspDimensions d;
    writeStl(dir / "vessel.stl", vesselMesh(d), StlFormat::binary);
    const TriangleMesh back = readStl(dir / "vessel.stl");
    EXPECT_EQ(back.name, "vessel");
    EXPECT_NO_THROW(checkClosed(back, (dir / "vessel.stl").string()));
    EXPECT_NEAR(closedVolume(back) / liquidVolume(d, d.vesselHeight), 1.0, 1e-4);
}
