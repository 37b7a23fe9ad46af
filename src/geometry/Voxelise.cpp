#include "geometry/Voxelise.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tabletsim {

namespace {

using i64 = std::int64_t;

// A triangle projected onto x–y in integer coordinates. Exact integer edge functions make the
// crossing test watertight: the two triangles sharing an edge evaluate exactly opposite values
// there, so no ray slips through a shared edge or counts it twice.
struct Projected {
    std::array<i64, 3> x;
    std::array<i64, 3> y;
    std::array<double, 3> z;
    int delta; // winding change for a ray going +z: +1 entering (normal z < 0), −1 leaving
};

// Twice the signed area of (a, b, p): positive when p lies left of a → b.
inline i64 orient(i64 ax, i64 ay, i64 bx, i64 by, i64 px, i64 py) {
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// The sign of an edge function after moving p by (ε, ε²) (simulation of simplicity,
// Edelsbrunner & Mücke 1990): a ray through an edge or vertex then belongs to exactly one of
// the triangles meeting there, whichever way they are stored, and to no zero-area triangle.
inline bool edgePositive(i64 w, i64 ax, i64 ay, i64 bx, i64 by) {
    if (w != 0) return w > 0;
    if (by != ay) return by < ay;
    return bx > ax;
}

// Whether the ray at (px, py) crosses t, and at which z.
inline bool crossing(const Projected& t, i64 px, i64 py, double& z) {
    const i64 w0 = orient(t.x[1], t.y[1], t.x[2], t.y[2], px, py);
    const i64 w1 = orient(t.x[2], t.y[2], t.x[0], t.y[0], px, py);
    const i64 w2 = orient(t.x[0], t.y[0], t.x[1], t.y[1], px, py);
    const bool ccw = t.delta < 0; // counter-clockwise seen from +z: normal up
    if (edgePositive(w0, t.x[1], t.y[1], t.x[2], t.y[2]) != ccw) return false;
    if (edgePositive(w1, t.x[2], t.y[2], t.x[0], t.y[0]) != ccw) return false;
    if (edgePositive(w2, t.x[0], t.y[0], t.x[1], t.y[1]) != ccw) return false;
    const double b0 = double(w0), b1 = double(w1), b2 = double(w2);
    z = (b0 * t.z[0] + b1 * t.z[1] + b2 * t.z[2]) / (b0 + b1 + b2); // barycentric interpolation
    return true;
}

// Per thread: one column's covered lengths (cell units) and a difference array for the cells
// an interval covers completely, so a long interval costs O(1).
struct ColumnAccumulator {
    std::vector<double> partial;
    std::vector<double> full;
    explicit ColumnAccumulator(int nz) : partial(std::size_t(nz), 0.0), full(std::size_t(nz) + 1, 0.0) {}

    void clear() {
        std::fill(partial.begin(), partial.end(), 0.0);
        std::fill(full.begin(), full.end(), 0.0);
    }
    // Adds the interval [ta, tb) in cell units along z, clipped to [0, nz).
    void add(double ta, double tb) {
        const double nz = double(partial.size());
        ta = std::max(ta, 0.0);
        tb = std::min(tb, nz);
        if (!(tb > ta)) return;
        const int ka = std::min(int(std::floor(ta)), int(partial.size()) - 1);
        const int kb = std::min(int(std::floor(tb)), int(partial.size()));
        if (ka == kb) {
            partial[std::size_t(ka)] += tb - ta;
            return;
        }
        partial[std::size_t(ka)] += double(ka + 1) - ta;
        full[std::size_t(ka) + 1] += 1.0;
        full[std::size_t(kb)] -= 1.0;
        if (kb < int(partial.size())) partial[std::size_t(kb)] += tb - double(kb);
    }
};

} // namespace

int voxeliseThreads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

std::vector<float> insideFraction(const TriangleMesh& mesh, const LatticeBox& box, int subSamples, double zClipTop) {
    if (!(box.dx > 0) || !std::isfinite(box.dx))
        throw InputError("voxelisation of '" + mesh.name + "': the cell size must be positive, got " +
                         std::to_string(box.dx));
    if (box.n[0] < 1 || box.n[1] < 1 || box.n[2] < 1)
        throw InputError("voxelisation of '" + mesh.name + "': the lattice needs at least one cell in each direction");
    if (subSamples < 1 || subSamples > 64)
        throw InputError("voxelisation of '" + mesh.name + "': subSamples must be 1–64, got " +
                         std::to_string(subSamples));

    const int n0 = box.n[0], n1 = box.n[1], nz = box.n[2];
    std::vector<float> fraction(box.cells(), 0.0f);

    // Triangles whose x–y footprint meets the lattice, in cell units (u, v) from the origin.
    struct Kept {
        std::array<double, 3> u, v;
        std::size_t triangle;
    };
    std::vector<Kept> kept;
    double maxAbs = std::max(n0, n1);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        Kept k{};
        for (int c = 0; c < 3; ++c) {
            k.u[std::size_t(c)] = (tri.v[std::size_t(c)].x - box.origin.x) / box.dx;
            k.v[std::size_t(c)] = (tri.v[std::size_t(c)].y - box.origin.y) / box.dx;
        }
        const auto [uMin, uMax] = std::minmax({k.u[0], k.u[1], k.u[2]});
        const auto [vMin, vMax] = std::minmax({k.v[0], k.v[1], k.v[2]});
        if (uMax < 0 || vMax < 0 || uMin > n0 || vMin > n1) continue;
        maxAbs = std::max({maxAbs, std::abs(uMin), std::abs(uMax), std::abs(vMin), std::abs(vMax)});
        k.triangle = t;
        kept.push_back(k);
    }
    // 2^20 steps per cell (sub-nanometre at tabletsim resolutions), fewer when a huge triangle
    // would overflow: |coordinate| ≤ 2^29 keeps every edge function below 2^62.
    const double scale = std::min(1048576.0, 536870912.0 / maxAbs);

    std::vector<Projected> tris;
    std::vector<std::array<int, 4>> footprint; // column range i0, i1, j0, j1 (inclusive)
    tris.reserve(kept.size());
    for (const Kept& k : kept) {
        const Triangle& tri = mesh.triangles[k.triangle];
        Projected p{};
        for (std::size_t c = 0; c < 3; ++c) {
            p.x[c] = std::llround(k.u[c] * scale);
            p.y[c] = std::llround(k.v[c] * scale);
            p.z[c] = tri.v[c].z;
        }
        const i64 area = orient(p.x[0], p.y[0], p.x[1], p.y[1], p.x[2], p.y[2]);
        if (area == 0) continue; // vertical walls cover no ray
        p.delta = area > 0 ? -1 : +1;
        const auto [uMin, uMax] = std::minmax({k.u[0], k.u[1], k.u[2]});
        const auto [vMin, vMax] = std::minmax({k.v[0], k.v[1], k.v[2]});
        footprint.push_back({std::max(0, int(std::floor(uMin))), std::min(n0 - 1, int(std::floor(uMax))),
                             std::max(0, int(std::floor(vMin))), std::min(n1 - 1, int(std::floor(vMax)))});
        tris.push_back(p);
    }

    // A long thin triangle (a fan of a cap) has a bounding box far larger than itself: bin it
    // only into columns it can touch (no edge has all four column corners strictly outside).
    const bool exactBinning = scale >= 4.0 * subSamples;
    auto touches = [&](const Projected& t, int i, int j) {
        if (!exactBinning) return true;
        const i64 cx[4] = {std::llround(i * scale), std::llround((i + 1) * scale), std::llround((i + 1) * scale),
                           std::llround(i * scale)};
        const i64 cy[4] = {std::llround(j * scale), std::llround(j * scale), std::llround((j + 1) * scale),
                           std::llround((j + 1) * scale)};
        for (int e = 0; e < 3; ++e) {
            const int a = e, b = (e + 1) % 3;
            bool allOutside = true;
            for (int c = 0; c < 4 && allOutside; ++c) {
                const i64 w = orient(t.x[std::size_t(a)], t.y[std::size_t(a)], t.x[std::size_t(b)], t.y[std::size_t(b)],
                                     cx[c], cy[c]);
                allOutside = t.delta < 0 ? w < 0 : w > 0;
            }
            if (allOutside) return false;
        }
        return true;
    };
    const std::size_t columns = std::size_t(n0) * std::size_t(n1);
    std::vector<std::uint32_t> start(columns + 1, 0);
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const auto& f = footprint[t];
        for (int j = f[2]; j <= f[3]; ++j)
            for (int i = f[0]; i <= f[1]; ++i)
                if (touches(tris[t], i, j)) ++start[std::size_t(i) + std::size_t(n0) * std::size_t(j) + 1];
    }
    for (std::size_t c = 0; c < columns; ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> binned(start[columns]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t t = 0; t < tris.size(); ++t) {
            const auto& f = footprint[t];
            for (int j = f[2]; j <= f[3]; ++j)
                for (int i = f[0]; i <= f[1]; ++i)
                    if (touches(tris[t], i, j))
                        binned[fill[std::size_t(i) + std::size_t(n0) * std::size_t(j)]++] = std::uint32_t(t);
        }
    }

    const double weight = 1.0 / double(subSamples * subSamples);
    const double zTop = std::min(zClipTop, std::numeric_limits<double>::max());
    const double oz = box.origin.z, dx = box.dx;

#ifdef _OPENMP
#pragma omp parallel
#endif
    {
        ColumnAccumulator column(nz);
        std::vector<float> row(std::size_t(n0) * std::size_t(nz));
        std::vector<std::pair<double, int>> hits;
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
        for (int j = 0; j < n1; ++j) {
            std::fill(row.begin(), row.end(), 0.0f);
            bool rowTouched = false;
            for (int i = 0; i < n0; ++i) {
                const std::size_t col = std::size_t(i) + std::size_t(n0) * std::size_t(j);
                if (start[col] == start[col + 1]) continue; // no surface above or below: outside
                column.clear();
                bool touched = false;
                for (int b = 0; b < subSamples; ++b) {
                    const i64 py = std::llround((j + (b + 0.5) / subSamples) * scale);
                    for (int a = 0; a < subSamples; ++a) {
                        const i64 px = std::llround((i + (a + 0.5) / subSamples) * scale);
                        hits.clear();
                        for (std::uint32_t s = start[col]; s < start[col + 1]; ++s) {
                            double z;
                            const Projected& t = tris[binned[s]];
                            if (crossing(t, px, py, z)) hits.emplace_back(z, t.delta);
                        }
                        if (hits.empty()) continue;
                        std::sort(hits.begin(), hits.end());
                        // Winding number > 0 is inside: overlapping shells give their union.
                        int winding = 0;
                        double zIn = 0;
                        for (const auto& [z, d] : hits) {
                            const int before = winding;
                            winding += d;
                            if (before <= 0 && winding > 0)
                                zIn = z;
                            else if (before > 0 && winding <= 0 && zIn < zTop) {
                                column.add((zIn - oz) / dx, (std::min(z, zTop) - oz) / dx);
                                touched = true;
                            }
                        }
                        if (winding > 0 && zIn < zTop) { // an open surface: inside to the top
                            column.add((zIn - oz) / dx, (zTop - oz) / dx);
                            touched = true;
                        }
                    }
                }
                if (!touched) continue;
                rowTouched = true;
                double full = 0;
                for (int k = 0; k < nz; ++k) {
                    full += column.full[std::size_t(k)];
                    const double f = (full + column.partial[std::size_t(k)]) * weight;
                    row[std::size_t(k) * std::size_t(n0) + std::size_t(i)] = float(std::clamp(f, 0.0, 1.0));
                }
            }
            if (!rowTouched) continue;
            for (int k = 0; k < nz; ++k)
                std::copy_n(row.begin() + std::ptrdiff_t(std::size_t(k) * std::size_t(n0)), n0,
                            fraction.begin() + std::ptrdiff_t(box.index(0, j, k)));
        }
    }
    return fraction;
}

} // namespace tabletsim
