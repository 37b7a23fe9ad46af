// Mass in a closed static USP vessel (voxelised from its STL surface, walls as PSM solid
// fractions, filled to the rim) over 1000 steps: the path the real vessel takes.
#include "LbmTestSupport.h"
#include "geometry/UspGeometry.h"
#include "geometry/Voxelise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace tabletsim;
using namespace tabletsim::lbm;
using namespace tabletsim::lbm::test;

namespace {

template <class T>
double vesselMassDrift(const std::vector<float>& eps, const LatticeBox& box, const std::string& op) {
    FlowField<T> field(box.n);
    // A swirl inside, at rest in the walls: something for the walls to stop.
    initialise<T>(field, [&](int x, int y, int z) {
        const double s = 1.0 - eps[box.index(x, y, z)];
        const double cx = x - 0.5 * box.n[0], cy = y - 0.5 * box.n[1];
        return State{1.0 + 0.001 * std::sin(0.3 * z), {-0.002 * cy * s, 0.002 * cx * s, 0.0}};
    });
    KernelParameters p;
    p.omega = 1.0 / 0.5015; // USP conditions: τ − ½ ≈ 1.5e-3 (DESIGN.md §4)
    p.smagorinsky = 0.14;
    const auto kernel = selectKernel<T>({op, true, true, false});
    SolidField solid;
    solid.fraction = eps.data();
    const double m0 = totalMass(field);
    for (int s = 0; s < 1000; ++s) kernel(field, p, solid);
    return std::abs(totalMass(field) / m0 - 1.0);
}

} // namespace

TEST(VesselMass, ClosedStaticVesselConservesMass) {
    UspDimensions dims; // nominal USP <711> vessel
    const TriangleMesh vessel = vesselMesh(dims);
    const double dx = 4e-3; // 4 mm cells keep the test short; the path is the same
    LatticeBox box;
    box.dx = dx;
    box.n = {int(std::ceil(dims.vesselDiameter / dx)) + 2, int(std::ceil(dims.vesselDiameter / dx)) + 2,
             int(std::ceil(dims.vesselHeight / dx)) + 2};
    box.origin = {-0.5 * box.n[0] * dx, -0.5 * box.n[1] * dx, -dx};
    std::vector<float> eps = insideFraction(vessel, box);
    for (float& e : eps) e = 1.0f - e; // solid = outside the liquid space
    for (const char* op : {"trt", "regularized"}) {
        const double d64 = vesselMassDrift<double>(eps, box, op);
        const double d32 = vesselMassDrift<float>(eps, box, op);
        std::printf("closed vessel %dx%dx%d, %s + LES, tau - 1/2 = 1.5e-3, 1000 steps: mass drift %.2e (fp64), %.2e "
                    "(fp32)\n",
                    box.n[0], box.n[1], box.n[2], op, d64, d32);
        EXPECT_LT(d64, 1e-12) << op;
        EXPECT_LT(d32, 1e-6) << op;
    }
}
