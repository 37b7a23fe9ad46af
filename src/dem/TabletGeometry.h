#pragma once
// The geometry of a compact from its particles alone, for a tablet whose axis is the z axis
// (centred on x = y = 0): the envelope cylinder read off the particle surfaces, and the volume
// the solid really fills in it (the union of the spheres, an overlap counted once). The sum of
// sphere volumes over the largest radial extent, which the compaction reported before, counts
// every contact overlap twice and lets one stray particle set the diameter.
//
// Positions are 3 per particle (x, y, z); `include` picks the particles of the tablet (non-zero)
// and may be empty for all of them.
#include <cstddef>
#include <numbers>
#include <vector>

namespace tabletsim::dem {

struct TabletEnvelope {
    double radius = 0, bottom = 0, top = 0, height = 0; // m; height = top - bottom
    double binSize = 0;       // m, the bin edge: one particle diameter (twice the median radius)
    std::size_t sideBins = 0; // (sector, height) bins that held a particle: the radius is their median
    std::size_t faceBins = 0; // (x, y) columns over the inner part: bottom and top are their medians
    double volume() const { return std::numbers::pi * radius * radius * height; }
};

// The radius is the median over (sector, height-bin) of the outermost surface distance
// hypot(x, y) + r; bottom and top are the medians over (x, y) columns within 0.7 of that radius
// of the lowest z - r and the highest z + r. Bins are one particle diameter on a side (the
// sectors' arc measured at the outer surface), so a bin holds about one particle of the wall
// layer. Throws tabletsim::Error when no particle is included or the sizes disagree.
TabletEnvelope envelopeFromSurfaces(const std::vector<double>& x, const std::vector<double>& radius,
                                    const std::vector<char>& include);

// The grid spacing unionVolumeInside takes for 0: an eighth of the smallest included radius.
double defaultSpacing(const std::vector<double>& radius, const std::vector<char>& include);

// The union of the spheres inside the envelope cylinder, sampled on a cell-centred grid.
struct UnionSample {
    double volume = 0;         // m³, solid points × the volume of one grid cell
    double envelopeVolume = 0; // m³, π R² H exactly
    double fraction = 0;       // solid points / points inside the cylinder
    double spacing = 0;        // m, the spacing used (x, y and z each shrunk to fit the box exactly)
    std::size_t cylinderPoints = 0, solidPoints = 0;
};

// Counts the points of a regular grid of `spacing` (≤ 0: defaultSpacing) inside the envelope
// cylinder that lie in at least one sphere; a cell list of the largest diameter keeps it
// O(points). Throws tabletsim::Error for an envelope without volume.
UnionSample sampleUnionInside(const std::vector<double>& x, const std::vector<double>& radius,
                              const std::vector<char>& include, const TabletEnvelope& env, double spacing = 0);
inline double unionVolumeInside(const std::vector<double>& x, const std::vector<double>& radius,
                                const std::vector<char>& include, const TabletEnvelope& env, double spacing = 0) {
    return sampleUnionInside(x, radius, include, env, spacing).volume;
}

struct SolidFraction {
    double honest = 0;  // the union of the spheres inside the envelope / the envelope (the sampled fraction)
    double nominal = 0; // the sum of the sphere volumes / the envelope volume: overlaps twice, parts outside kept
    double unionVolume = 0, sphereVolume = 0, envelopeVolume = 0; // m³
};

SolidFraction solidFraction(const std::vector<double>& x, const std::vector<double>& radius,
                            const std::vector<char>& include, const TabletEnvelope& env, double spacing = 0);

} // namespace tabletsim::dem
