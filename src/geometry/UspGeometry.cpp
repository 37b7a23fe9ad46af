#include "geometry/UspGeometry.h"

#include "core/Dict.h"
#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace tabletsim {

namespace {

constexpr double pi = std::numbers::pi;

// USP <711> Apparatus 2 tolerances (DESIGN.md §7), the one place these numbers live. The
// bottom chord and arc radius are nominal in USP; ±1 mm is our allowance.
struct Tolerance {
    const char* section;
    const char* key;
    double UspDimensions::*member;
    double min;
    double max;
    const char* unit;
    const char* source;
};
constexpr Tolerance uspTolerances[] = {
    {"vessel", "diameter", &UspDimensions::vesselDiameter, 0.098, 0.106, "m", "USP <711>"},
    {"vessel", "height", &UspDimensions::vesselHeight, 0.160, 0.210, "m", "USP <711>"},
    {"vessel", "fillVolume", &UspDimensions::fillVolume, 5.0e-4, 1.0e-3, "m³", "usual (500–1000 mL)"},
    {"paddle", "topChord", &UspDimensions::topChord, 0.0740, 0.0750, "m", "USP <711>"},
    {"paddle", "bottomChord", &UspDimensions::bottomChord, 0.041, 0.043, "m", "USP <711>"},
    {"paddle", "bladeHeight", &UspDimensions::bladeHeight, 0.0185, 0.0195, "m", "USP <711>"},
    {"paddle", "arcRadius", &UspDimensions::arcRadius, 0.0405, 0.0425, "m", "USP <711>"},
    {"paddle", "bladeThickness", &UspDimensions::bladeThickness, 0.003, 0.005, "m", "USP <711>"},
    {"paddle", "shaftDiameter", &UspDimensions::shaftDiameter, 0.0094, 0.0101, "m", "USP <711>"},
    {"paddle", "bladeClearance", &UspDimensions::bladeClearance, 0.023, 0.027, "m", "USP <711>"},
};

std::string num(double v) {
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
}

// A regular N-gon of circumradius f·r has the area of the circle of radius r when
// f = √(2π / (N sin(2π/N))): round shapes then keep their exact volume at any N.
double areaPreservingFactor(int segments) {
    const double a = 2 * pi / segments;
    return std::sqrt(a / std::sin(a));
}

std::vector<Vec3> ring(double radius, double z, int segments) {
    std::vector<Vec3> r(static_cast<std::size_t>(segments));
    for (int m = 0; m < segments; ++m) {
        const double theta = 2 * pi * m / segments;
        r[std::size_t(m)] = {radius * std::cos(theta), radius * std::sin(theta), z};
    }
    return r;
}

void addTriangle(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c) {
    mesh.triangles.push_back(makeTriangle(a, b, c));
}

// Side of a band between a lower and an upper ring, normals pointing away from the axis.
void addBand(TriangleMesh& mesh, const std::vector<Vec3>& lower, const std::vector<Vec3>& upper) {
    const std::size_t n = lower.size();
    for (std::size_t m = 0; m < n; ++m) {
        const std::size_t next = (m + 1) % n;
        addTriangle(mesh, lower[m], lower[next], upper[next]);
        addTriangle(mesh, lower[m], upper[next], upper[m]);
    }
}

// A disc as a fan; normal +z when `up`.
void addDisc(TriangleMesh& mesh, const Vec3& centre, const std::vector<Vec3>& rim, bool up) {
    const std::size_t n = rim.size();
    for (std::size_t m = 0; m < n; ++m) {
        const std::size_t next = (m + 1) % n;
        if (up)
            addTriangle(mesh, centre, rim[m], rim[next]);
        else
            addTriangle(mesh, centre, rim[next], rim[m]);
    }
}

TriangleMesh cylinder(double radius, double z0, double z1, int segments) {
    TriangleMesh mesh;
    const double r = radius * areaPreservingFactor(segments);
    const auto bottom = ring(r, z0, segments), top = ring(r, z1, segments);
    addDisc(mesh, {0, 0, z0}, bottom, false);
    addBand(mesh, bottom, top);
    addDisc(mesh, {0, 0, z1}, top, true);
    return mesh;
}

// Vessel radius at height z above the inside bottom (hemisphere below z = R).
double vesselRadiusAt(const UspDimensions& d, double z) {
    const double R = d.vesselRadius();
    if (z >= R) return R;
    if (z <= 0) return 0;
    return std::sqrt(std::max(0.0, R * R - (R - z) * (R - z)));
}

// Blade outline in the x–z plane, counter-clockwise with x right and z up: bottom chord, right
// corner arc, right side, top chord, left side, left corner arc.
std::vector<std::pair<double, double>> bladeOutline(const UspDimensions& d) {
    const double zc = d.bladeClearance, Ra = d.arcRadius;
    const double zArc = zc + std::sqrt(Ra * Ra - 0.25 * d.bottomChord * d.bottomChord); // centre on the shaft axis
    const double alphaBottom = std::asin(0.5 * d.bottomChord / Ra);                     // from straight down
    const double alphaTop = std::asin(std::min(1.0, 0.5 * d.topChord / Ra));
    const int arcSegments = std::max(8, int(std::ceil((alphaTop - alphaBottom) / (2 * pi / d.segments))));
    const double zTop = zc + d.bladeHeight;

    std::vector<std::pair<double, double>> right; // bottom-right corner up to the top-right corner
    right.emplace_back(0.5 * d.bottomChord, zc);
    for (int s = 1; s <= arcSegments; ++s) {
        const double alpha = alphaBottom + (alphaTop - alphaBottom) * s / arcSegments;
        right.emplace_back(Ra * std::sin(alpha), zArc - Ra * std::cos(alpha));
    }
    right.back().first = 0.5 * d.topChord;
    if (d.bladeSideLength() > 1e-9 * d.bladeHeight)
        right.emplace_back(0.5 * d.topChord, zTop);
    else
        right.back().second = zTop;

    std::vector<std::pair<double, double>> outline = right;
    for (auto it = right.rbegin(); it != right.rend(); ++it) outline.emplace_back(-it->first, it->second);
    return outline;
}

TriangleMesh blade(const UspDimensions& d) {
    const auto outline = bladeOutline(d);
    const double y = 0.5 * d.bladeThickness;
    const std::size_t n = outline.size();
    double cx = 0, cz = 0;
    for (const auto& [x, z] : outline) {
        cx += x;
        cz += z;
    }
    cx /= double(n);
    cz /= double(n);
    TriangleMesh mesh;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        const Vec3 f0{outline[i].first, -y, outline[i].second}, f1{outline[j].first, -y, outline[j].second};
        const Vec3 b0{outline[i].first, y, outline[i].second}, b1{outline[j].first, y, outline[j].second};
        addTriangle(mesh, {cx, -y, cz}, f0, f1); // front face, normal −y (convex: a fan is fine)
        addTriangle(mesh, {cx, y, cz}, b1, b0);  // back face, normal +y
        addTriangle(mesh, f0, b0, b1);           // rim, normal outward in the x–z plane
        addTriangle(mesh, f0, b1, f1);
    }
    return mesh;
}

int shaftSegments(const UspDimensions& d) {
    return std::max(32, d.segments / 4);
}

} // namespace

double UspDimensions::bladeSideLength() const {
    const double Ra = arcRadius, hb = 0.5 * bottomChord, ht = 0.5 * topChord;
    if (!(Ra >= ht) || !(Ra > hb)) return -1.0;
    // The arc rises √(Ra² − (b/2)²) − √(Ra² − (t/2)²) from the bottom chord to x = t/2.
    return bladeHeight - (std::sqrt(Ra * Ra - hb * hb) - std::sqrt(Ra * Ra - ht * ht));
}

double liquidVolume(const UspDimensions& d, double h) {
    const double R = d.vesselRadius();
    if (h <= 0) return 0;
    if (h <= R) return pi * h * h * (3 * R - h) / 3; // spherical cap
    return 2.0 / 3.0 * pi * R * R * R + pi * R * R * (h - R);
}

double fillHeight(const UspDimensions& d) {
    const double capacity = liquidVolume(d, d.vesselHeight);
    if (!(d.fillVolume > 0) || d.fillVolume > capacity)
        throw InputError("vessel.fillVolume = " + num(d.fillVolume) + " m³ does not fit the vessel (capacity " +
                         num(capacity) + " m³ up to height " + num(d.vesselHeight) + " m)");
    double lo = 0, hi = d.vesselHeight; // liquidVolume is increasing in h: bisection
    for (int it = 0; it < 200 && hi - lo > 1e-15 * d.vesselHeight; ++it) {
        const double mid = 0.5 * (lo + hi);
        (liquidVolume(d, mid) < d.fillVolume ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

TriangleMesh vesselMesh(const UspDimensions& d, int meridianSegments) {
    const double R = d.vesselRadius();
    const int N = d.segments;
    const double f = areaPreservingFactor(N);
    // Meridian: M chords over the quarter circle lose segments of area R²Δφ³/12 each at
    // radius ≈ R sin φ; by Pappus the hemisphere then lacks ≈ πR³Δφ²/6, a fraction
    // Δφ²/4 = π²/(16M²) of 2πR³/3. M = ⌈π/(4√1e-4)⌉ = 79 keeps it below 1e-4; the x–y
    // faceting costs nothing (area-preserving radius).
    const int M = meridianSegments > 0 ? meridianSegments : int(std::ceil(pi / (4 * std::sqrt(1e-4))));
    std::vector<std::vector<Vec3>> rings;
    for (int k = 1; k <= M; ++k) {
        const double phi = 0.5 * pi * k / M; // from the bottom pole
        const double z = k == M ? R : R - R * std::cos(phi);
        rings.push_back(ring(f * R * std::sin(phi), z, N));
    }
    TriangleMesh mesh;
    mesh.name = "vessel";
    addDisc(mesh, {0, 0, 0}, rings.front(), false); // pole fan, normal down
    for (std::size_t k = 0; k + 1 < rings.size(); ++k) addBand(mesh, rings[k], rings[k + 1]);
    const auto top = ring(f * R, d.vesselHeight, N);
    addBand(mesh, rings.back(), top);
    addDisc(mesh, {0, 0, d.vesselHeight}, top, true);
    return mesh;
}

TriangleMesh rotatedAboutAxis(TriangleMesh mesh, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    for (Triangle& t : mesh.triangles) {
        for (Vec3& p : t.v) p = {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
        t.normal = geometricNormal(t.v);
    }
    return mesh;
}

TriangleMesh paddleMesh(const UspDimensions& d, double angle_rad) {
    if (d.bladeSideLength() < 0)
        throw InputError("paddle: topChord = " + num(d.topChord) + " m, bottomChord = " + num(d.bottomChord) +
                         " m, arcRadius = " + num(d.arcRadius) + " m and bladeHeight = " + num(d.bladeHeight) +
                         " m make no blade (the corner arcs need more height than the blade has)");
    TriangleMesh mesh = blade(d);
    mesh.append(cylinder(0.5 * d.shaftDiameter, d.bladeClearance, d.vesselHeight, shaftSegments(d)));
    mesh.name = "paddle";
    return angle_rad == 0.0 ? mesh : rotatedAboutAxis(std::move(mesh), angle_rad);
}

TriangleMesh dieMesh(const UspDimensions& d) {
    const int N = std::max(64, d.segments / 2);
    const double r = 0.5 * d.dieDiameter * areaPreservingFactor(N);
    const auto bottom = ring(r, 0.0, N), top = ring(r, d.dieHeight, N);
    TriangleMesh mesh;
    mesh.name = "die";
    for (std::size_t m = 0; m < bottom.size(); ++m) { // as addBand, reversed: normals towards the axis
        const std::size_t next = (m + 1) % bottom.size();
        addTriangle(mesh, bottom[m], top[next], bottom[next]);
        addTriangle(mesh, bottom[m], top[m], top[next]);
    }
    return mesh;
}

TriangleMesh punchMesh(const UspDimensions& d) {
    const int N = std::max(64, d.segments / 2);
    TriangleMesh mesh;
    mesh.name = "punch";
    addDisc(mesh, {0, 0, 0}, ring(0.5 * d.punchDiameter() * areaPreservingFactor(N), 0.0, N), false);
    return mesh;
}

double bladeArea(const UspDimensions& d) {
    const double Ra = d.arcRadius;
    // ∫√(Ra² − u²) du = (u√(Ra² − u²) + Ra² asin(u/Ra)) / 2
    auto F = [Ra](double u) {
        return 0.5 * (u * std::sqrt(std::max(0.0, Ra * Ra - u * u)) + Ra * Ra * std::asin(u / Ra));
    };
    const double u0 = std::sqrt(Ra * Ra - 0.25 * d.bottomChord * d.bottomChord);
    const double u1 = std::sqrt(Ra * Ra - 0.25 * d.topChord * d.topChord);
    return d.bladeSideLength() * d.topChord + 2 * (F(u0) - F(u1));
}

double paddleVolume(const UspDimensions& d) {
    const double rs = 0.5 * d.shaftDiameter, a = 0.5 * d.bladeThickness;
    // Shaft cross-section inside the blade's slab |y| ≤ a, over the blade height.
    const double strip = a >= rs ? pi * rs * rs : 2 * (a * std::sqrt(rs * rs - a * a) + rs * rs * std::asin(a / rs));
    return bladeArea(d) * d.bladeThickness + pi * rs * rs * (d.vesselHeight - d.bladeClearance) - strip * d.bladeHeight;
}

UspDimensions readUspDimensions(const Dict& geometry, std::vector<std::string>& warnings) {
    UspDimensions d;
    const Dict vessel = geometry.sub("vessel");
    const Dict paddle = geometry.sub("paddle");
    const Dict die = geometry.sub("die");

    d.vesselDiameter = vessel.number("diameter", Range::positive());
    d.vesselHeight = vessel.number("height", Range::positive());
    d.fillVolume = vessel.number("fillVolume", Range::positive());
    d.segments = int(vessel.integer("segments", Range::between(16, 65536)));
    if (d.vesselHeight <= d.vesselRadius())
        vessel.fail("height", "the vessel (" + num(d.vesselHeight) +
                                  " m) must be taller than the radius of its "
                                  "hemispherical bottom (" +
                                  num(d.vesselRadius()) + " m)");
    const double capacity = liquidVolume(d, d.vesselHeight);
    if (d.fillVolume >= capacity)
        vessel.fail("fillVolume", num(d.fillVolume) + " m³ does not fit the vessel (capacity " + num(capacity) +
                                      " m³ up to its rim at " + num(d.vesselHeight) + " m)");

    d.topChord = paddle.number("topChord", Range::positive());
    d.bottomChord = paddle.number("bottomChord", Range::positive());
    d.bladeHeight = paddle.number("bladeHeight", Range::positive());
    d.arcRadius = paddle.number("arcRadius", Range::positive());
    d.bladeThickness = paddle.number("bladeThickness", Range::positive());
    d.shaftDiameter = paddle.number("shaftDiameter", Range::positive());
    d.bladeClearance = paddle.number("bladeClearance", Range::positive());
    if (d.bottomChord >= d.topChord)
        paddle.fail("bottomChord", num(d.bottomChord) + " m must be shorter than topChord (" + num(d.topChord) + " m)");
    if (d.arcRadius < 0.5 * d.topChord)
        paddle.fail("arcRadius", num(d.arcRadius) + " m is less than half the top chord (" + num(0.5 * d.topChord) +
                                     " m): the corner arcs, centred on the shaft axis, cannot reach the blade sides");
    if (d.bladeSideLength() < 0)
        paddle.fail("bladeHeight", "with topChord = " + num(d.topChord) + " m, bottomChord = " + num(d.bottomChord) +
                                       " m and arcRadius = " + num(d.arcRadius) + " m the corner arcs rise " +
                                       num(d.bladeHeight - d.bladeSideLength()) +
                                       " m, more than bladeHeight = " + num(d.bladeHeight) +
                                       " m (the vertical sides would be " + num(d.bladeSideLength()) + " m long)");
    if (d.shaftDiameter >= d.bottomChord)
        paddle.fail("shaftDiameter",
                    num(d.shaftDiameter) + " m must be less than bottomChord (" + num(d.bottomChord) + " m)");
    if (d.bladeThickness >= d.bottomChord)
        paddle.fail("bladeThickness",
                    num(d.bladeThickness) + " m must be less than bottomChord (" + num(d.bottomChord) + " m)");
    // Every blade corner must lie inside the vessel wall (the wall narrows in the hemisphere).
    for (const auto& [x, z] : bladeOutline(d)) {
        const double reach = std::hypot(x, 0.5 * d.bladeThickness);
        if (reach >= vesselRadiusAt(d, z))
            paddle.fail("bladeClearance", "the blade does not fit in the vessel: its edge at x = " + num(x) +
                                              " m, z = " + num(z) + " m reaches " + num(reach) +
                                              " m from the axis, where the wall is at " + num(vesselRadiusAt(d, z)) +
                                              " m (raise bladeClearance or shorten the chords)");
    }
    const double liquidTop = fillHeight(d);
    if (d.bladeClearance + d.bladeHeight >= liquidTop)
        paddle.fail("bladeClearance", "the blade top at z = " + num(d.bladeClearance + d.bladeHeight) +
                                          " m (bladeClearance + bladeHeight) is not below the liquid surface at z = " +
                                          num(liquidTop) + " m (vessel.fillVolume = " + num(d.fillVolume) + " m³)");

    d.dieDiameter = die.number("diameter", Range::positive());
    d.dieHeight = die.number("height", Range::positive());
    d.punchClearance = die.number("punchClearance", Range::atLeast(0.0));
    if (d.punchDiameter() <= 0)
        die.fail("punchClearance", "twice the radial clearance (" + num(2 * d.punchClearance) +
                                       " m) must be less than the die diameter (" + num(d.dieDiameter) + " m)");
    geometry.checkUnknown();

    for (const Tolerance& t : uspTolerances) {
        const double v = d.*t.member;
        const double slack = 1e-9 * t.max; // 0.0740 typed by the user is inside 0.0740–0.0750
        if (v >= t.min - slack && v <= t.max + slack) continue;
        const Dict& section = std::string(t.section) == "vessel" ? vessel : paddle;
        warnings.push_back(section.where(t.key) + ": warning: " + t.section + "." + t.key + " = " + num(v) + " " +
                           t.unit + " is outside the " + t.source + " range " + num(t.min) + "–" + num(t.max) + " " +
                           t.unit);
    }
    return d;
}

} // namespace tabletsim
