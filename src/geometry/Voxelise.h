#pragma once
// Closed triangle surfaces → volume fraction inside per lattice cell (the solid or liquid
// fraction the LBM boundary and PSM coupling need).
#include "geometry/Stl.h"
#include "geometry/Vec3.h"

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace tabletsim {

// Cell (i, j, k) spans origin + [i, i+1)·dx × [j, j+1)·dx × [k, k+1)·dx (m).
struct LatticeBox {
    Vec3 origin;
    double dx = 0;
    std::array<int, 3> n{0, 0, 0};

    std::size_t cells() const { return std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]); }
    // x fastest, as every field in tabletsim.
    std::size_t index(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(n[0]) * (std::size_t(j) + std::size_t(n[1]) * std::size_t(k));
    }
};

// Volume fraction of each cell inside the mesh (index as LatticeBox::index), for one or more
// closed, outward-oriented shells (checkClosed): overlapping shells give their union.
// Rays along +z through subSamples² sub-cell centres per cell; along z each ray's covered
// length is exact, so the result is exact in z and converges as subSamples⁻² (smooth surfaces)
// in x–y. Whatever lies above zClipTop (m) counts as outside — e.g. a liquid surface.
// Uses OpenMP threads (OMP_NUM_THREADS) when built with OpenMP.
std::vector<float> insideFraction(const TriangleMesh& mesh, const LatticeBox& box, int subSamples = 4,
                                  double zClipTop = std::numeric_limits<double>::infinity());

// Threads insideFraction will use (1 without OpenMP).
int voxeliseThreads();

} // namespace tabletsim
