#pragma once
// Small closed shapes for the geometry tests.
#include "geometry/Stl.h"

#include <numbers>
#include <string>

namespace tabletsim::test {

// Flips every triangle whose normal points towards `centre` (valid for convex shapes).
inline void orientOutward(TriangleMesh& mesh, const Vec3& centre) {
    for (Triangle& t : mesh.triangles) {
        const Vec3 c = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
        if (dot(cross(t.v[1] - t.v[0], t.v[2] - t.v[0]), c - centre) < 0) std::swap(t.v[1], t.v[2]);
        t.normal = geometricNormal(t.v);
    }
}

inline TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi, const std::string& name = "box") {
    auto p = [&](int i, int j, int k) { return Vec3{i ? hi.x : lo.x, j ? hi.y : lo.y, k ? hi.z : lo.z}; };
    TriangleMesh m;
    m.name = name;
    auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
        m.triangles.push_back(makeTriangle(a, b, c));
        m.triangles.push_back(makeTriangle(a, c, d));
    };
    quad(p(0, 0, 0), p(1, 0, 0), p(1, 1, 0), p(0, 1, 0));
    quad(p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1));
    quad(p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1));
    quad(p(0, 1, 0), p(1, 1, 0), p(1, 1, 1), p(0, 1, 1));
    quad(p(0, 0, 0), p(0, 1, 0), p(0, 1, 1), p(0, 0, 1));
    quad(p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1));
    orientOutward(m, (lo + hi) / 2.0);
    return m;
}

// Latitude–longitude sphere: `around` segments, `rings` bands from pole to pole.
inline TriangleMesh sphereMesh(const Vec3& c, double r, int around = 256, int rings = 128) {
    const double pi = std::numbers::pi;
    auto at = [&](int k, int m) {
        if (k == 0) return c + Vec3{0, 0, -r};
        if (k == rings) return c + Vec3{0, 0, r};
        const double phi = pi * k / rings, theta = 2 * pi * (m % around) / around;
        return c + Vec3{r * std::sin(phi) * std::cos(theta), r * std::sin(phi) * std::sin(theta), -r * std::cos(phi)};
    };
    TriangleMesh mesh;
    mesh.name = "sphere";
    for (int k = 0; k < rings; ++k)
        for (int m = 0; m < around; ++m) {
            if (k > 0) mesh.triangles.push_back(makeTriangle(at(k, m), at(k, m + 1), at(k + 1, m + 1)));
            if (k + 1 < rings) mesh.triangles.push_back(makeTriangle(at(k, m), at(k + 1, m + 1), at(k + 1, m)));
        }
    orientOutward(mesh, c);
    return mesh;
}

} // namespace tabletsim::test
