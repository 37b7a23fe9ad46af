#include "TabletGeometry.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace tabletsim::dem {

namespace {

constexpr double pi = std::numbers::pi;

std::size_t checkedCount(const std::vector<double>& x, const std::vector<double>& radius,
                         const std::vector<char>& include, const char* what) {
    const std::size_t n = radius.size();
    if (x.size() != 3 * n || (!include.empty() && include.size() != n))
        throw Error(std::string(what) + ": " + std::to_string(x.size()) + " coordinates, " + std::to_string(n) +
                    " radii and " + std::to_string(include.size()) +
                    " include flags do not describe the same particles");
    return n;
}

bool taken(const std::vector<char>& include, std::size_t i) {
    return include.empty() || include[i];
}

// The upper median: with an even count the larger of the middle two.
double median(std::vector<double> v) {
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

double percentile(std::vector<double> v, double p) {
    const auto at = v.begin() + static_cast<std::ptrdiff_t>(p * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), at, v.end());
    return *at;
}

// Two signed bin indices in one hash key; a stray far away only adds a key, never a dense range.
std::int64_t key(std::int64_t a, std::int64_t b) {
    return a * 4294967296LL + b;
}
std::int64_t bin(double v, double size) {
    return static_cast<std::int64_t>(std::floor(v / size));
}

} // namespace

TabletEnvelope envelopeFromSurfaces(const std::vector<double>& x, const std::vector<double>& radius,
                                    const std::vector<char>& include) {
    const std::size_t n = checkedCount(x, radius, include, "tablet envelope");
    std::vector<double> radii, outer;
    for (std::size_t i = 0; i < n; ++i)
        if (taken(include, i)) {
            radii.push_back(radius[i]);
            outer.push_back(std::hypot(x[3 * i], x[3 * i + 1]) + radius[i]);
        }
    if (radii.empty()) throw Error("tablet envelope: no particle is on the tablet");

    TabletEnvelope env;
    // The median radius: a few fines or lumps do not set the bin size.
    env.binSize = 2.0 * median(radii);
    const double d = env.binSize;
    // Only to count the sectors: 95 % of the surfaces lie within it, whatever a few strays do.
    const double scale = percentile(outer, 0.95);
    const auto sectors = static_cast<std::int64_t>(std::max(4.0, std::round(2.0 * pi * scale / d)));

    std::unordered_map<std::int64_t, double> side;
    for (std::size_t i = 0; i < n; ++i) {
        if (!taken(include, i)) continue;
        const double angle = std::atan2(x[3 * i + 1], x[3 * i]) + pi; // [0, 2π]
        const auto s = std::min(sectors - 1, static_cast<std::int64_t>(angle / (2.0 * pi) * sectors));
        const double r = std::hypot(x[3 * i], x[3 * i + 1]) + radius[i];
        auto [it, fresh] = side.try_emplace(key(s, bin(x[3 * i + 2], d)), r);
        if (!fresh) it->second = std::max(it->second, r);
    }
    std::vector<double> sideOuter;
    for (const auto& [k, r] : side) sideOuter.push_back(r);
    // The median, not the maximum: a stray particle or a burr sets its own bin, not the tablet.
    env.radius = median(sideOuter);
    env.sideBins = sideOuter.size();

    // The faces over the inner part only: the rim of an ejected tablet rounds off and chips.
    std::unordered_map<std::int64_t, std::pair<double, double>> columns;
    auto faceColumns = [&](double inner) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!taken(include, i) || std::hypot(x[3 * i], x[3 * i + 1]) > inner) continue;
            const double low = x[3 * i + 2] - radius[i], high = x[3 * i + 2] + radius[i];
            auto [it, fresh] = columns.try_emplace(key(bin(x[3 * i], d), bin(x[3 * i + 1], d)), low, high);
            if (!fresh) it->second = {std::min(it->second.first, low), std::max(it->second.second, high)};
        }
    };
    faceColumns(0.7 * env.radius);
    if (columns.empty()) faceColumns(1e300); // a tablet about as narrow as its particles
    std::vector<double> lows, highs;
    for (const auto& [k, c] : columns) {
        lows.push_back(c.first);
        highs.push_back(c.second);
    }
    // Medians again: a particle resting on the top face sets one column.
    env.bottom = median(lows);
    env.top = median(highs);
    env.height = env.top - env.bottom;
    env.faceBins = lows.size();
    return env;
}

double defaultSpacing(const std::vector<double>& radius, const std::vector<char>& include) {
    double smallest = 1e300;
    for (std::size_t i = 0; i < radius.size(); ++i)
        if (taken(include, i) && radius[i] > 0) smallest = std::min(smallest, radius[i]);
    if (smallest == 1e300) throw Error("union volume: no particle with a radius is on the tablet");
    // r/8 samples one sphere's volume to 0.3 % rms, 1.5 % at worst (tests/dem/TabletGeometryTest.cpp);
    // over a tablet's many spheres the errors mostly average out.
    return smallest / 8.0;
}

UnionSample sampleUnionInside(const std::vector<double>& x, const std::vector<double>& radius,
                              const std::vector<char>& include, const TabletEnvelope& env, double spacing) {
    const std::size_t n = checkedCount(x, radius, include, "union volume");
    if (!(env.radius > 0) || !(env.top > env.bottom))
        throw Error("union volume: the envelope (radius " + std::to_string(env.radius) + " m, height " +
                    std::to_string(env.top - env.bottom) + " m) holds no volume");
    if (!(spacing > 0)) spacing = defaultSpacing(radius, include);

    const double R = env.radius, H = env.top - env.bottom;
    UnionSample out;
    out.envelopeVolume = pi * R * R * H;
    // Whole cells across the box [-R, R]² × [bottom, top]: the spacing shrinks a little to fit.
    const auto nxy = static_cast<std::int64_t>(std::ceil(2.0 * R / spacing));
    const auto nz = static_cast<std::int64_t>(std::ceil(H / spacing));
    const double hxy = 2.0 * R / static_cast<double>(nxy), hz = H / static_cast<double>(nz);
    out.spacing = std::max(hxy, hz);

    // The cell list: cells of the largest diameter over the box and one cell beyond it, so the
    // centre of every sphere reaching into the box lies in it and a point's sphere lies in its
    // cell or a neighbour.
    double largest = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (taken(include, i)) largest = std::max(largest, 2.0 * radius[i]);
    if (!(largest > 0)) return out;
    const double c = largest;
    const double x0 = -R - c, z0 = env.bottom - c;
    const auto cxy = static_cast<std::int64_t>(std::ceil((2.0 * R + 2.0 * c) / c));
    const auto cz = static_cast<std::int64_t>(std::ceil((H + 2.0 * c) / c));
    auto cellOf = [&](double px, double py, double pz) -> std::int64_t {
        const auto i = static_cast<std::int64_t>(std::floor((px - x0) / c));
        const auto j = static_cast<std::int64_t>(std::floor((py - x0) / c));
        const auto k = static_cast<std::int64_t>(std::floor((pz - z0) / c));
        if (i < 0 || j < 0 || k < 0 || i >= cxy || j >= cxy || k >= cz) return -1;
        return (k * cxy + j) * cxy + i;
    };
    // Compressed rows: start[cell] .. start[cell + 1] index the spheres, stored (x, y, z, r²).
    std::vector<std::int64_t> start(static_cast<std::size_t>(cxy * cxy * cz + 1), 0);
    std::vector<std::int64_t> home(n, -1);
    for (std::size_t i = 0; i < n; ++i)
        if (taken(include, i) && radius[i] > 0) {
            home[i] = cellOf(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
            if (home[i] >= 0) ++start[static_cast<std::size_t>(home[i]) + 1];
        }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<double> sphere(4 * static_cast<std::size_t>(start.back()));
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        if (home[i] < 0) continue;
        double* s = &sphere[4 * static_cast<std::size_t>(fill[static_cast<std::size_t>(home[i])]++)];
        s[0] = x[3 * i], s[1] = x[3 * i + 1], s[2] = x[3 * i + 2], s[3] = radius[i] * radius[i];
    }

    const double R2 = R * R;
    for (std::int64_t k = 0; k < nz; ++k) {
        const double pz = env.bottom + (static_cast<double>(k) + 0.5) * hz;
        for (std::int64_t j = 0; j < nxy; ++j) {
            const double py = -R + (static_cast<double>(j) + 0.5) * hxy;
            for (std::int64_t i = 0; i < nxy; ++i) {
                const double px = -R + (static_cast<double>(i) + 0.5) * hxy;
                if (px * px + py * py > R2) continue;
                ++out.cylinderPoints;
                const std::int64_t home0 = cellOf(px, py, pz);
                const std::int64_t ci = home0 % cxy, cj = home0 / cxy % cxy, ck = home0 / (cxy * cxy);
                bool solid = false;
                // Stop at the first sphere that holds the point: an overlap is counted once.
                for (std::int64_t b = ck - 1; b <= ck + 1 && !solid; ++b)
                    for (std::int64_t a = cj - 1; a <= cj + 1 && !solid; ++a)
                        for (std::int64_t e = ci - 1; e <= ci + 1 && !solid; ++e) {
                            const auto cell = static_cast<std::size_t>((b * cxy + a) * cxy + e);
                            for (auto s = start[cell]; s < start[cell + 1]; ++s) {
                                const double* q = &sphere[4 * static_cast<std::size_t>(s)];
                                const double dx = px - q[0], dy = py - q[1], dz = pz - q[2];
                                if (dx * dx + dy * dy + dz * dz < q[3]) {
                                    solid = true;
                                    break;
                                }
                            }
                        }
                if (solid) ++out.solidPoints;
            }
        }
    }
    out.volume = static_cast<double>(out.solidPoints) * hxy * hxy * hz;
    out.fraction =
        out.cylinderPoints ? static_cast<double>(out.solidPoints) / static_cast<double>(out.cylinderPoints) : 0.0;
    return out;
}

SolidFraction solidFraction(const std::vector<double>& x, const std::vector<double>& radius,
                            const std::vector<char>& include, const TabletEnvelope& env, double spacing) {
    const UnionSample sample = sampleUnionInside(x, radius, include, env, spacing);
    SolidFraction f;
    for (std::size_t i = 0; i < radius.size(); ++i)
        if (taken(include, i)) f.sphereVolume += 4.0 / 3.0 * pi * radius[i] * radius[i] * radius[i];
    f.unionVolume = sample.volume;
    f.envelopeVolume = sample.envelopeVolume;
    f.nominal = f.sphereVolume / f.envelopeVolume;
    // The sampled fraction: the same points measure solid and cylinder, so the cylinder's
    // staircase boundary cancels.
    f.honest = sample.fraction;
    return f;
}

} // namespace tabletsim::dem
