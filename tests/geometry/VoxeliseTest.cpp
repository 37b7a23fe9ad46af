// Inside fractions from closed surfaces: exact cases, convergence, the winding rule.
#include "geometry/Voxelise.h"

#include "TestShapes.h"
#include "core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>

using namespace tabletsim;
using tabletsim::test::boxMesh;

namespace {

double insideVolume(const std::vector<float>& f, const LatticeBox& box) {
    return std::accumulate(f.begin(), f.end(), 0.0) * box.dx * box.dx * box.dx;
}

} // namespace

TEST(Voxelise, AlignedCubeIsExact) {
    const LatticeBox box{{0, 0, 0}, 0.1, {10, 10, 10}};
    const auto f = insideFraction(boxMesh({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}), box);
    ASSERT_EQ(f.size(), 1000u);
    EXPECT_NEAR(insideVolume(f, box), 0.216, 1e-9);
    EXPECT_FLOAT_EQ(f[box.index(5, 5, 5)], 1.0f);
    EXPECT_FLOAT_EQ(f[box.index(1, 5, 5)], 0.0f);
    EXPECT_FLOAT_EQ(f[box.index(5, 5, 9)], 0.0f);
}

TEST(Voxelise, ExactAlongZ) {
    // Faces cut the cells at arbitrary heights: z is integrated exactly, cell by cell.
    const LatticeBox box{{0, 0, 0}, 0.1, {4, 4, 10}};
    const auto f = insideFraction(boxMesh({0.1, 0.1, 0.137}, {0.3, 0.3, 0.7231}), box);
    EXPECT_NEAR(f[box.index(1, 1, 1)], 0.63, 1e-6);
    EXPECT_NEAR(f[box.index(1, 1, 7)], 0.231, 1e-6);
    EXPECT_NEAR(insideVolume(f, box), 0.04 * (0.7231 - 0.137), 1e-9);
    // The clip removes what lies above it, exactly.
    const auto clipped = insideFraction(boxMesh({0.1, 0.1, 0.137}, {0.3, 0.3, 0.7231}), box, 4, 0.4555);
    EXPECT_NEAR(clipped[box.index(2, 2, 4)], 0.555, 1e-6);
    EXPECT_NEAR(insideVolume(clipped, box), 0.04 * (0.4555 - 0.137), 1e-9);
}

TEST(Voxelise, RaysThroughEdgesAndVerticesCountOnce) {
    // Cell centres lie exactly on the cube's faces' diagonals, edges and corners.
    const LatticeBox box{{-0.1, -0.1, -0.1}, 0.1, {12, 12, 12}};
    const auto f = insideFraction(boxMesh({0.05, 0.05, 0.0}, {0.95, 0.95, 1.0}), box, 1);
    for (float v : f) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
    // Rays at x, y = 0.05 … 0.95 (10 per axis) are on or inside the boundary: either all ten
    // columns per axis count or the boundary ones drop, never a partial or doubled column.
    const double v = insideVolume(f, box);
    const double perColumn = 0.01 * 1.0;
    const double columns = v / perColumn;
    EXPECT_NEAR(columns, std::round(columns), 1e-6) << v;
    EXPECT_GE(columns, 64.0);
    EXPECT_LE(columns, 100.0);
    // Interior diagonal rays of the top and bottom faces see the cube exactly once.
    EXPECT_FLOAT_EQ(f[box.index(5, 5, 5)], 1.0f);
    EXPECT_FLOAT_EQ(f[box.index(6, 6, 5)], 1.0f);
}

TEST(Voxelise, SphereVolumeWithinHalfAPercentAtTwentyCellsAcross) {
    const double r = 0.01, dx = 2 * r / 20;
    const TriangleMesh sphere = test::sphereMesh({0.0013, -0.0021, 0.0007}, r);
    const LatticeBox box{{-r - 2 * dx, -r - 3 * dx, -r - 2 * dx}, dx, {25, 26, 25}};
    const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double voxel = insideVolume(insideFraction(sphere, box), box);
    const double error = voxel / exact - 1;
    std::cout << "sphere, 20 cells across: relative volume error " << error << " (mesh "
              << closedVolume(sphere) / exact - 1 << ")\n";
    EXPECT_LT(std::abs(error), 5e-3);
}

TEST(Voxelise, OverlappingShellsGiveTheirUnion) {
    TriangleMesh two = boxMesh({0, 0, 0}, {0.2, 0.2, 0.2});
    two.append(boxMesh({0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}));
    const LatticeBox box{{-0.05, -0.05, -0.05}, 0.05, {8, 8, 8}};
    const auto f = insideFraction(two, box);
    EXPECT_NEAR(insideVolume(f, box), 2 * 0.008 - 0.001, 1e-9);
    for (float v : f) ASSERT_LE(v, 1.0f);
    EXPECT_FLOAT_EQ(f[box.index(3, 3, 3)], 1.0f); // inside both
}

TEST(Voxelise, MeshOutsideTheLatticeStillCounts) {
    // The box covers only the middle of a tall cube: crossings below and above still count.
    const LatticeBox box{{0, 0, 0.4}, 0.1, {4, 4, 2}};
    const auto f = insideFraction(boxMesh({0.1, 0.1, -5}, {0.3, 0.3, 5}), box);
    EXPECT_NEAR(insideVolume(f, box), 0.2 * 0.2 * 0.2, 1e-9);
}

TEST(Voxelise, RefusesABadLattice) {
    const TriangleMesh cube = boxMesh({0, 0, 0}, {1, 1, 1});
    EXPECT_THROW(insideFraction(cube, LatticeBox{{0, 0, 0}, 0.0, {2, 2, 2}}), InputError);
    EXPECT_THROW(insideFraction(cube, LatticeBox{{0, 0, 0}, 0.1, {2, 0, 2}}), InputError);
    EXPECT_THROW(insideFraction(cube, LatticeBox{{0, 0, 0}, 0.1, {2, 2, 2}}, 0), InputError);
}
