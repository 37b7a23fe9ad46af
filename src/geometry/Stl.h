#pragma once
// Triangle surfaces and their STL files (ASCII and binary), plus the checks a surface must
// pass before it is voxelised: closed, consistently oriented, outward normals.
#include "geometry/Vec3.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace tabletsim {

struct Triangle {
    std::array<Vec3, 3> v;
    // Unit normal by the right-hand rule on v (the vertex order is what counts; readStl
    // recomputes it because many writers leave the stored normal zero or stale).
    Vec3 normal;
};

// The unit normal of the vertex order v0 → v1 → v2; zero for a degenerate triangle.
Vec3 geometricNormal(const std::array<Vec3, 3>& v);
Triangle makeTriangle(const Vec3& a, const Vec3& b, const Vec3& c);

struct Bounds {
    Vec3 min;
    Vec3 max;
    double diagonal() const { return norm(max - min); }
};

struct TriangleMesh {
    std::string name;
    std::vector<Triangle> triangles;

    // Axis-aligned box of all vertices; an empty mesh gives min = max = 0.
    Bounds bounds() const;
    // Appends other's triangles (e.g. two shells that together make a paddle).
    void append(const TriangleMesh& other);
};

enum class StlFormat { ascii, binary };

// Reads an ASCII or binary STL (decided by content, not by the first word: binary files may
// begin with "solid"). Every `solid … endsolid` block of an ASCII file goes into the one mesh.
// Throws InputError naming the file and the line (ASCII) or triangle and byte offset (binary).
TriangleMesh readStl(const std::filesystem::path& path);

// Writes via "<file>.tmp" renamed over <file>, so no reader sees a half-written surface.
// Binary stores single precision (the STL format); ASCII writes the shortest text that reads
// back to the same double.
void writeStl(const std::filesystem::path& path, const TriangleMesh& mesh, StlFormat format = StlFormat::binary);

struct SurfaceCheck {
    std::size_t vertices = 0; // after welding
    std::size_t edges = 0;
    std::size_t degenerateTriangles = 0; // zero area; harmless for the volume, reported
    std::vector<std::string> warnings;
};

// Welds vertices closer than 1e-9 of the bounding-box diagonal, then requires every edge to
// be shared by exactly two triangles that traverse it in opposite directions. Throws
// InputError naming `name`, the number of open (or non-manifold, or inconsistently oriented)
// edges and where one of them is; also when the enclosed volume is not positive (normals
// point inwards). Degenerate triangles come back as warnings.
SurfaceCheck checkClosed(const TriangleMesh& mesh, const std::string& name);

// Enclosed volume by the divergence theorem, Σ v0·(v1×v2)/6 (m³). Positive for a closed
// surface with outward normals; negative means the normals point inwards.
double closedVolume(const TriangleMesh& mesh);

} // namespace tabletsim
