#pragma once
// Which particles touch: the pairs whose spheres overlap, found on a grid of cells one largest
// diameter wide (each pair once, i < j, in index order).
#include "dem/Liggghts.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace tabletsim::dem {

std::vector<std::pair<std::size_t, std::size_t>> touchingPairs(const Particles& p);

// Contacts per particle (the coordination number) from those pairs.
std::vector<std::int32_t> coordination(const Particles& p);

} // namespace tabletsim::dem
