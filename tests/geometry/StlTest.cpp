// STL reading and writing, and the closed-surface checks.
#include "geometry/Stl.h"

#include "TestShapes.h"
#include "TestSupport.h"
#include "core/Error.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>

using namespace tabletsim;
using tabletsim::test::boxMesh;
using tabletsim::test::readFile;
using tabletsim::test::TempDir;

namespace {

void writeFile(const std::filesystem::path& p, const std::string& data) {
    std::ofstream out(p, std::ios::binary);
    out << data;
}

// The message of the InputError that f throws (fails the test when none is thrown).
template <class F>
std::string inputErrorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError thrown";
    return {};
}

const char* asciiCube = R"(solid cube
  facet normal 0 0 -1
    outer loop
      vertex 0 0 0
      vertex 0 1 0
      vertex 1 1 0
    endloop
  endfacet
endsolid cube
)";

} // namespace

TEST(Stl, AsciiRoundTripIsExact) {
    const TempDir dir;
    const TriangleMesh cube = boxMesh({0.1, -0.2, 1.0 / 3.0}, {0.7, 0.35, 1.25}, "my cube");
    writeStl(dir / "cube.stl", cube, StlFormat::ascii);
    EXPECT_FALSE(std::filesystem::exists(dir / "cube.stl.tmp"));
    const TriangleMesh back = readStl(dir / "cube.stl");
    EXPECT_EQ(back.name, "my cube");
    ASSERT_EQ(back.triangles.size(), cube.triangles.size());
    for (std::size_t t = 0; t < cube.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(back.triangles[t].v[k], cube.triangles[t].v[k]);
}

TEST(Stl, BinaryRoundTripToFloatPrecision) {
    const TempDir dir;
    const TriangleMesh sphere = test::sphereMesh({0.01, 0.02, 0.03}, 0.005, 32, 16);
    writeStl(dir / "sphere.stl", sphere, StlFormat::binary);
    EXPECT_EQ(std::filesystem::file_size(dir / "sphere.stl"), 84 + 50 * sphere.triangles.size());
    const TriangleMesh back = readStl(dir / "sphere.stl");
    EXPECT_EQ(back.name, "sphere");
    ASSERT_EQ(back.triangles.size(), sphere.triangles.size());
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(back.triangles[t].v[k][c], double(float(sphere.triangles[t].v[k][c])));
        EXPECT_NEAR(dot(back.triangles[t].normal, sphere.triangles[t].normal), 1.0, 1e-5);
    }
}

TEST(Stl, SeveralSolidsGoIntoOneMesh) {
    const TempDir dir;
    writeStl(dir / "a.stl", boxMesh({0, 0, 0}, {1, 1, 1}, "first"), StlFormat::ascii);
    writeStl(dir / "b.stl", boxMesh({2, 0, 0}, {3, 1, 1}, "second"), StlFormat::ascii);
    writeFile(dir / "both.stl", readFile(dir / "a.stl") + readFile(dir / "b.stl"));
    const TriangleMesh both = readStl(dir / "both.stl");
    EXPECT_EQ(both.name, "first");
    EXPECT_EQ(both.triangles.size(), 24u);
    EXPECT_NEAR(closedVolume(both), 2.0, 1e-12);
}

TEST(Stl, BinaryWhoseHeaderSaysSolidIsReadAsBinary) {
    const TempDir dir;
    TriangleMesh cube = boxMesh({0, 0, 0}, {1, 2, 3}, "solid cube exported by some CAD facet");
    writeStl(dir / "cube.stl", cube, StlFormat::binary);
    EXPECT_EQ(readFile(dir / "cube.stl").substr(0, 5), "solid");
    const TriangleMesh back = readStl(dir / "cube.stl");
    EXPECT_EQ(back.triangles.size(), 12u);
    EXPECT_NEAR(closedVolume(back), 6.0, 1e-6);
}

TEST(Stl, BrokenFilesAreRefusedNamingTheFile) {
    const TempDir dir;
    const auto good = dir / "good.stl";
    writeStl(good, boxMesh({0, 0, 0}, {1, 1, 1}), StlFormat::binary);
    const std::string data = readFile(good);

    const auto truncated = dir / "truncated.stl";
    writeFile(truncated, data.substr(0, data.size() - 30));
    std::string msg = inputErrorOf([&] { readStl(truncated); });
    EXPECT_NE(msg.find(truncated.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    EXPECT_NE(msg.find("triangle 11"), std::string::npos) << msg;

    const auto longer = dir / "longer.stl";
    writeFile(longer, data + std::string(7, '\0'));
    msg = inputErrorOf([&] { readStl(longer); });
    EXPECT_NE(msg.find("count mismatch"), std::string::npos) << msg;

    std::string withNan = data;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(withNan.data() + 84 + 50 * 3 + 12 + 4, &nan, 4); // triangle 3, vertex 1, y
    const auto nanFile = dir / "nan.stl";
    writeFile(nanFile, withNan);
    msg = inputErrorOf([&] { readStl(nanFile); });
    EXPECT_NE(msg.find("triangle 3 (byte offset 234)"), std::string::npos) << msg;

    const auto missing = dir / "missing.stl";
    msg = inputErrorOf([&] { readStl(missing); });
    EXPECT_NE(msg.find(missing.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;

    const auto empty = dir / "empty.stl";
    writeFile(empty, "");
    msg = inputErrorOf([&] { readStl(empty); });
    EXPECT_NE(msg.find(empty.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("empty"), std::string::npos) << msg;

    const auto noFacets = dir / "noFacets.stl";
    writeFile(noFacets, "solid nothing\nendsolid nothing\n");
    msg = inputErrorOf([&] { readStl(noFacets); });
    EXPECT_NE(msg.find("empty mesh"), std::string::npos) << msg;

    const auto emptyBinary = dir / "emptyBinary.stl";
    writeFile(emptyBinary, std::string(84, '\0'));
    msg = inputErrorOf([&] { readStl(emptyBinary); });
    EXPECT_NE(msg.find("empty mesh"), std::string::npos) << msg;
}

TEST(Stl, AsciiErrorsGiveTheLine) {
    const TempDir dir;
    auto refuse = [&](const std::string& from, const std::string& to) {
        std::string text = asciiCube;
        text.replace(text.find(from), from.size(), to);
        const auto file = dir / "bad.stl";
        writeFile(file, text);
        return inputErrorOf([&] { readStl(file); });
    };
    const std::string file = (dir / "bad.stl").string();
    std::string msg = refuse("vertex 0 1 0", "vertex 0 1.0.0 0");
    EXPECT_NE(msg.find(file + ":5:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'1.0.0'"), std::string::npos) << msg;

    msg = refuse("vertex 1 1 0", "vertx 1 1 0");
    EXPECT_NE(msg.find(file + ":6:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected 'vertex'"), std::string::npos) << msg;

    msg = refuse("vertex 0 0 0", "vertex nan 0 0");
    EXPECT_NE(msg.find(file + ":4:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;

    msg = refuse("endsolid cube\n", "");
    EXPECT_NE(msg.find("endsolid"), std::string::npos) << msg;
}

TEST(Stl, ClosedSurfacesPass) {
    const SurfaceCheck cube = checkClosed(boxMesh({0, 0, 0}, {1, 1, 1}), "cube");
    EXPECT_EQ(cube.vertices, 8u);
    EXPECT_EQ(cube.edges, 18u);
    EXPECT_TRUE(cube.warnings.empty());
    EXPECT_NO_THROW(checkClosed(test::sphereMesh({0, 0, 0}, 1.0, 64, 32), "sphere"));

    // Positions that differ by rounding are welded.
    TriangleMesh jittered = boxMesh({0, 0, 0}, {1, 1, 1});
    jittered.triangles[0].v[0].x += 1e-13;
    EXPECT_NO_THROW(checkClosed(jittered, "jittered"));

    // A zero-area triangle is reported, not fatal.
    TriangleMesh withSliver = boxMesh({0, 0, 0}, {1, 1, 1});
    withSliver.triangles.push_back(makeTriangle({0, 0, 0}, {0, 0, 0}, {1, 0, 0}));
    const SurfaceCheck sliver = checkClosed(withSliver, "sliver");
    EXPECT_EQ(sliver.degenerateTriangles, 1u);
    ASSERT_EQ(sliver.warnings.size(), 1u);
    EXPECT_NE(sliver.warnings[0].find("triangle 12"), std::string::npos) << sliver.warnings[0];
}

TEST(Stl, OpenSurfaceIsRefusedWithTheCountOfOpenEdges) {
    TriangleMesh open = boxMesh({0, 0, 0}, {1, 1, 1});
    open.triangles.erase(open.triangles.begin() + 5);
    const std::string msg = inputErrorOf([&] { checkClosed(open, "constant/geometry/vessel.stl"); });
    EXPECT_NE(msg.find("constant/geometry/vessel.stl"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 open edges"), std::string::npos) << msg;
    EXPECT_NE(msg.find("edge from ("), std::string::npos) << msg;
}

TEST(Stl, FlippedTrianglesAndInwardNormalsAreRefused) {
    TriangleMesh oneFlipped = boxMesh({0, 0, 0}, {1, 1, 1});
    std::swap(oneFlipped.triangles[2].v[1], oneFlipped.triangles[2].v[2]);
    std::string msg = inputErrorOf([&] { checkClosed(oneFlipped, "flipped"); });
    EXPECT_NE(msg.find("3 edges whose two triangles have inconsistent orientation"), std::string::npos) << msg;

    TriangleMesh inward = boxMesh({0, 0, 0}, {1, 1, 1});
    for (Triangle& t : inward.triangles) std::swap(t.v[1], t.v[2]);
    EXPECT_NEAR(closedVolume(inward), -1.0, 1e-12);
    msg = inputErrorOf([&] { checkClosed(inward, "inward"); });
    EXPECT_NE(msg.find("inwards"), std::string::npos) << msg;
}
