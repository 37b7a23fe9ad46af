#include "geometry/Stl.h"

#include "core/Error.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_map>

namespace tabletsim {

namespace {

constexpr std::size_t binaryHeaderBytes = 80;
constexpr std::size_t binaryPreambleBytes = 84; // header + uint32 triangle count
constexpr std::size_t binaryTriangleBytes = 50; // 12 floats + uint16 attribute

std::string formatNumber(double v) {
    std::ostringstream s;
    s.precision(9);
    s << v;
    return s.str();
}

std::string formatPoint(const Vec3& p) {
    std::ostringstream s;
    s.precision(9);
    s << '(' << p.x << ", " << p.y << ", " << p.z << ") m";
    return s.str();
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::error_code ec;
        const bool exists = std::filesystem::exists(path, ec);
        throw InputError(path.string() + ": error: cannot open STL file" +
                         (exists ? " (permission denied or not a file)" : " (no such file)"));
    }
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path.string() + ": error: reading the STL file failed");
    return data;
}

// STL binary is little-endian whatever the host.
std::uint32_t readLe32(const char* p) {
    const auto* u = reinterpret_cast<const unsigned char*>(p);
    return std::uint32_t(u[0]) | (std::uint32_t(u[1]) << 8) | (std::uint32_t(u[2]) << 16) | (std::uint32_t(u[3]) << 24);
}
void writeLe32(std::string& out, std::uint32_t v) {
    for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
}
float readFloat(const char* p) {
    return std::bit_cast<float>(readLe32(p));
}
void writeFloat(std::string& out, double v) {
    writeLe32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

bool startsWithSolid(const std::string& data) {
    std::size_t i = 0;
    while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
    return lower(std::string_view(data).substr(i, 5)) == "solid";
}

// Binary STL almost always holds NUL or control bytes (attributes, small floats); text never.
bool isText(const std::string& data) {
    return std::none_of(data.begin(), data.end(), [](char ch) {
        const auto c = static_cast<unsigned char>(ch);
        return (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') || c == 0x7f;
    });
}

bool containsFacet(const std::string& data) {
    return lower(data).find("facet") != std::string::npos;
}

std::string trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n\f\v");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r\n\f\v");
    return std::string(s.substr(first, last - first + 1));
}

// Tokens of an ASCII STL with the line each starts on, for messages.
class AsciiLexer {
public:
    AsciiLexer(std::string_view data, std::string file) : data_(data), file_(std::move(file)) {}

    bool next(std::string_view& token) {
        skipSpace();
        if (pos_ >= data_.size()) return false;
        const std::size_t start = pos_;
        while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
        token = data_.substr(start, pos_ - start);
        tokenLine_ = line_;
        return true;
    }
    // The rest of the current line (a solid's name, which may hold spaces).
    std::string restOfLine() {
        const std::size_t start = pos_;
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
        return trim(data_.substr(start, pos_ - start));
    }
    std::size_t line() const { return tokenLine_; }
    std::size_t endLine() const { return line_; }

    [[noreturn]] void fail(const std::string& what, std::size_t atLine) const {
        throw InputError(file_ + ":" + std::to_string(atLine) + ": error: " + what);
    }
    [[noreturn]] void fail(const std::string& what) const { fail(what, tokenLine_); }

    void expect(std::string_view keyword, const std::string& context) {
        std::string_view t;
        if (!next(t)) fail("unexpected end of file: expected '" + std::string(keyword) + "' " + context, line_);
        if (lower(t) != keyword)
            fail("expected '" + std::string(keyword) + "' " + context + ", got '" + std::string(t) + "'");
    }
    double number(const std::string& what) {
        std::string_view t;
        if (!next(t)) fail("unexpected end of file: expected " + what, line_);
        std::string_view digits = t;
        if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1); // from_chars refuses '+'
        double v = 0;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (ec != std::errc() || end != digits.data() + digits.size())
            fail("expected a number for " + what + ", got '" + std::string(t) + "'");
        return v;
    }

private:
    void skipSpace() {
        while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
            if (data_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    std::string_view data_;
    std::string file_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    std::size_t tokenLine_ = 1;
};

Triangle fromVertices(const std::array<Vec3, 3>& v, const Vec3& storedNormal) {
    Triangle t{v, geometricNormal(v)};
    if (t.normal == Vec3{} && isFinite(storedNormal)) t.normal = normalised(storedNormal);
    return t;
}

TriangleMesh readAscii(const std::string& data, const std::string& file) {
    TriangleMesh mesh;
    AsciiLexer lex(data, file);
    std::string_view token;
    std::size_t solids = 0;
    while (lex.next(token)) {
        if (lower(token) != "solid") lex.fail("expected 'solid', got '" + std::string(token) + "'");
        const std::string name = lex.restOfLine();
        if (solids++ == 0) mesh.name = name;
        while (true) {
            if (!lex.next(token))
                lex.fail("unexpected end of file: 'endsolid' missing (the file is truncated?)", lex.endLine());
            const std::string word = lower(token);
            if (word == "endsolid") {
                lex.restOfLine();
                break;
            }
            if (word != "facet") lex.fail("expected 'facet' or 'endsolid', got '" + std::string(token) + "'");
            const std::string facet = "facet " + std::to_string(mesh.triangles.size() + 1);
            lex.expect("normal", "after 'facet' (" + facet + ")");
            Vec3 normal;
            for (int c = 0; c < 3; ++c) normal[c] = lex.number("the normal of " + facet);
            lex.expect("outer", "(" + facet + ")");
            lex.expect("loop", "after 'outer' (" + facet + ")");
            std::array<Vec3, 3> v;
            for (int k = 0; k < 3; ++k) {
                const std::string vertex = "vertex " + std::to_string(k + 1) + " of " + facet;
                lex.expect("vertex", "(" + vertex + ")");
                for (int c = 0; c < 3; ++c) {
                    v[k][c] = lex.number("coordinate " + std::string(1, char('x' + c)) + " of " + vertex);
                    if (!std::isfinite(v[k][c]))
                        lex.fail("coordinate " + std::string(1, char('x' + c)) + " of " + vertex +
                                 " is not finite (NaN or infinity)");
                }
            }
            lex.expect("endloop", "after three vertices (" + facet + "; STL facets are triangles)");
            lex.expect("endfacet", "(" + facet + ")");
            mesh.triangles.push_back(fromVertices(v, normal));
        }
    }
    return mesh;
}

TriangleMesh readBinary(const std::string& data, const std::string& file) {
    if (data.size() < binaryPreambleBytes)
        throw InputError(file + ": error: truncated binary STL: " + std::to_string(data.size()) +
                         " bytes, shorter than the 84-byte header and triangle count");
    const std::uint64_t count = readLe32(data.data() + binaryHeaderBytes);
    const std::uint64_t expected = binaryPreambleBytes + binaryTriangleBytes * count;
    if (data.size() < expected) {
        const std::uint64_t complete = (data.size() - binaryPreambleBytes) / binaryTriangleBytes;
        throw InputError(file + ": error: truncated binary STL: the header announces " + std::to_string(count) +
                         " triangles (" + std::to_string(expected) + " bytes) but the file has " +
                         std::to_string(data.size()) + " bytes; triangle " + std::to_string(complete) +
                         " at byte offset " + std::to_string(binaryPreambleBytes + binaryTriangleBytes * complete) +
                         " is incomplete");
    }
    if (data.size() > expected)
        throw InputError(file + ": error: binary STL triangle count mismatch: the header announces " +
                         std::to_string(count) + " triangles (" + std::to_string(expected) +
                         " bytes) but the file has " + std::to_string(data.size()) +
                         " bytes (a damaged header, or an ASCII file without 'solid'?)");

    TriangleMesh mesh;
    const char* headerEnd = std::find(data.data(), data.data() + binaryHeaderBytes, '\0');
    mesh.name = trim(std::string_view(data.data(), static_cast<std::size_t>(headerEnd - data.data())));
    mesh.triangles.reserve(count);
    for (std::uint64_t t = 0; t < count; ++t) {
        const std::size_t offset = binaryPreambleBytes + binaryTriangleBytes * t;
        const char* p = data.data() + offset;
        const Vec3 normal{readFloat(p), readFloat(p + 4), readFloat(p + 8)};
        std::array<Vec3, 3> v;
        for (int k = 0; k < 3; ++k) {
            const char* q = p + 12 + 12 * k;
            v[k] = {readFloat(q), readFloat(q + 4), readFloat(q + 8)};
            if (!isFinite(v[k]))
                throw InputError(file + ": error: triangle " + std::to_string(t) + " (byte offset " +
                                 std::to_string(offset) + "): vertex " + std::to_string(k + 1) +
                                 " has a coordinate that is not finite (NaN or infinity)");
        }
        mesh.triangles.push_back(fromVertices(v, normal));
    }
    return mesh;
}

void appendNumber(std::string& out, double v) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v); // shortest round-trip form
    out.append(buf, ec == std::errc() ? end : buf);
}

std::string asciiText(const TriangleMesh& mesh) {
    std::string out;
    out.reserve(64 + mesh.triangles.size() * 260);
    const std::string name = mesh.name.empty() ? "tabletsim" : mesh.name;
    out += "solid " + name + "\n";
    for (const Triangle& t : mesh.triangles) {
        const Vec3 n = geometricNormal(t.v);
        out += "  facet normal ";
        for (int c = 0; c < 3; ++c) {
            if (c) out += ' ';
            appendNumber(out, n[c]);
        }
        out += "\n    outer loop\n";
        for (const Vec3& p : t.v) {
            out += "      vertex ";
            for (int c = 0; c < 3; ++c) {
                if (c) out += ' ';
                appendNumber(out, p[c]);
            }
            out += '\n';
        }
        out += "    endloop\n  endfacet\n";
    }
    out += "endsolid " + name + "\n";
    return out;
}

std::string binaryData(const TriangleMesh& mesh, const std::string& file) {
    if (mesh.triangles.size() > 0xffffffffull)
        throw Error(file + ": error: " + std::to_string(mesh.triangles.size()) + " triangles do not fit a binary STL");
    std::string out(binaryHeaderBytes, '\0');
    std::copy_n(mesh.name.begin(), std::min(mesh.name.size(), binaryHeaderBytes), out.begin());
    writeLe32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
    out.reserve(binaryPreambleBytes + binaryTriangleBytes * mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) {
        const Vec3 n = geometricNormal(t.v);
        for (int c = 0; c < 3; ++c) writeFloat(out, n[c]);
        for (const Vec3& p : t.v)
            for (int c = 0; c < 3; ++c) writeFloat(out, p[c]);
        out.append(2, '\0'); // attribute byte count: unused
    }
    return out;
}

void writeAtomically(const std::filesystem::path& path, const std::string& data) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw Error(path.string() + ": error: cannot write STL (cannot create " + tmp.string() + ")");
        out.write(data.data(), static_cast<std::streamsize>(data.size()));
        out.close();
        if (!out) {
            std::error_code ignore;
            std::filesystem::remove(tmp, ignore);
            throw Error(path.string() + ": error: writing STL failed (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignore;
        std::filesystem::remove(tmp, ignore);
        throw Error(path.string() + ": error: cannot rename " + tmp.string() + " over it: " + ec.message());
    }
}

} // namespace

Vec3 geometricNormal(const std::array<Vec3, 3>& v) {
    return normalised(cross(v[1] - v[0], v[2] - v[0]));
}

Triangle makeTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
    Triangle t{{a, b, c}, {}};
    t.normal = geometricNormal(t.v);
    return t;
}

Bounds TriangleMesh::bounds() const {
    if (triangles.empty()) return {};
    Bounds b{triangles.front().v[0], triangles.front().v[0]};
    for (const Triangle& t : triangles)
        for (const Vec3& p : t.v) {
            b.min = componentMin(b.min, p);
            b.max = componentMax(b.max, p);
        }
    return b;
}

void TriangleMesh::append(const TriangleMesh& other) {
    triangles.insert(triangles.end(), other.triangles.begin(), other.triangles.end());
}

TriangleMesh readStl(const std::filesystem::path& path) {
    const std::string file = path.string();
    const std::string data = slurp(path);
    if (data.empty()) throw InputError(file + ": error: empty STL file (0 bytes)");

    // "solid" at the start does not make a file ASCII (many binary writers put it in the
    // header); a size of exactly 84 + 50·count does make it binary unless it is plain text
    // with facets. Only text without a matching size is read as ASCII.
    const bool text = startsWithSolid(data) && isText(data);
    bool binary = !text;
    if (data.size() >= binaryPreambleBytes) {
        const std::uint64_t count = readLe32(data.data() + binaryHeaderBytes);
        if (binaryPreambleBytes + binaryTriangleBytes * count == data.size() && !(text && containsFacet(data)))
            binary = true;
    }
    TriangleMesh mesh = binary ? readBinary(data, file) : readAscii(data, file);
    if (mesh.triangles.empty())
        throw InputError(file + ": error: empty mesh: the " + std::string(binary ? "binary" : "ASCII") +
                         " STL holds no triangles");
    if (mesh.name.empty()) mesh.name = path.stem().string();
    return mesh;
}

void writeStl(const std::filesystem::path& path, const TriangleMesh& mesh, StlFormat format) {
    writeAtomically(path, format == StlFormat::ascii ? asciiText(mesh) : binaryData(mesh, path.string()));
}

double closedVolume(const TriangleMesh& mesh) {
    // Divergence theorem: each triangle with the origin spans a signed tetrahedron.
    double v = 0;
    for (const Triangle& t : mesh.triangles) v += dot(t.v[0], cross(t.v[1], t.v[2]));
    return v / 6.0;
}

SurfaceCheck checkClosed(const TriangleMesh& mesh, const std::string& name) {
    if (mesh.triangles.empty()) throw InputError(name + ": error: the surface has no triangles");
    const Bounds box = mesh.bounds();
    const double diagonal = box.diagonal();
    if (!(diagonal > 0)) throw InputError(name + ": error: the surface has zero extent (all vertices coincide)");
    const double tol = 1e-9 * diagonal;

    // Weld on a grid of cell size tol: two points within tol (per component) lie in the same
    // or neighbouring cells, so the 27 neighbours are the only candidates.
    struct KeyHash {
        std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
            return std::hash<std::int64_t>()(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
        }
    };
    std::unordered_map<std::array<std::int64_t, 3>, std::uint32_t, KeyHash> cells;
    std::vector<Vec3> vertices;
    auto weld = [&](const Vec3& p) -> std::uint32_t {
        std::array<std::int64_t, 3> key;
        for (int c = 0; c < 3; ++c) key[c] = static_cast<std::int64_t>(std::floor((p[c] - box.min[c]) / tol));
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
                    if (it == cells.end()) continue;
                    const Vec3 d = vertices[it->second] - p;
                    if (std::abs(d.x) <= tol && std::abs(d.y) <= tol && std::abs(d.z) <= tol) return it->second;
                }
        const auto id = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back(p);
        cells.emplace(key, id);
        return id;
    };

    SurfaceCheck report;
    std::size_t firstDegenerate = 0;
    // (min id, max id) packed, and whether the triangle runs min → max.
    std::vector<std::pair<std::uint64_t, bool>> edges;
    edges.reserve(3 * mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const std::array<std::uint32_t, 3> id{weld(tri.v[0]), weld(tri.v[1]), weld(tri.v[2])};
        const double longest =
            std::max({norm(tri.v[1] - tri.v[0]), norm(tri.v[2] - tri.v[1]), norm(tri.v[0] - tri.v[2])});
        const bool collapsed = id[0] == id[1] || id[1] == id[2] || id[2] == id[0];
        if (collapsed || norm(cross(tri.v[1] - tri.v[0], tri.v[2] - tri.v[0])) <= 1e-12 * longest * longest) {
            if (report.degenerateTriangles++ == 0) firstDegenerate = t;
        }
        if (collapsed) continue; // its edges cancel themselves; a sliver's edges still count
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = id[k], b = id[(k + 1) % 3];
            edges.emplace_back((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), a < b);
        }
    }
    std::sort(edges.begin(), edges.end());

    std::size_t open = 0, nonManifold = 0, misoriented = 0;
    std::uint64_t firstBad = 0;
    bool haveBad = false;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        std::size_t forward = 0;
        while (j < edges.size() && edges[j].first == edges[i].first) forward += edges[j++].second ? 1 : 0;
        const std::size_t uses = j - i;
        ++report.edges;
        bool bad = true;
        if (uses == 1)
            ++open;
        else if (uses > 2)
            ++nonManifold;
        else if (forward != 1)
            ++misoriented;
        else
            bad = false;
        if (bad && !haveBad) {
            firstBad = edges[i].first;
            haveBad = true;
        }
        i = j;
    }
    report.vertices = vertices.size();

    if (haveBad) {
        const Vec3& a = vertices[firstBad >> 32];
        const Vec3& b = vertices[firstBad & 0xffffffffu];
        std::string what = name + ": error: the surface is not closed: ";
        std::vector<std::string> parts;
        if (open) parts.push_back(std::to_string(open) + " open edges (used by one triangle only)");
        if (nonManifold) parts.push_back(std::to_string(nonManifold) + " edges shared by more than two triangles");
        if (misoriented)
            parts.push_back(std::to_string(misoriented) +
                            " edges whose two triangles have inconsistent orientation (normals flipped)");
        for (std::size_t p = 0; p < parts.size(); ++p) what += (p ? ", " : "") + parts[p];
        what += "; e.g. the edge from " + formatPoint(a) + " to " + formatPoint(b) + " (vertices welded within " +
                formatNumber(tol) + " m)";
        throw InputError(what);
    }

    const double volume = closedVolume(mesh);
    if (!(volume > 0))
        throw InputError(name + ": error: the enclosed volume is " + formatNumber(volume) +
                         " m³: the normals point inwards (reverse the vertex order of every triangle)");

    if (report.degenerateTriangles)
        report.warnings.push_back(name + ": warning: " + std::to_string(report.degenerateTriangles) +
                                  " degenerate (zero-area) triangles, e.g. triangle " +
                                  std::to_string(firstDegenerate) + " at " +
                                  formatPoint(mesh.triangles[firstDegenerate].v[0]));
    return report;
}

} // namespace tabletsim
