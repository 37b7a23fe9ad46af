#pragma once
// A solid moving with the velocity stored per cell (flags from markSolidInterior), for the
// tests and benchmarks that move one by hand. The arrays must outlive the field and keep their
// storage: the field holds their data pointers.
#include "StreamCollide.h"

#include <cstdint>
#include <vector>

namespace tabletsim::lbm {

inline SolidField movingSolid(const std::vector<float>& eps, const std::vector<float>& ux,
                              const std::vector<float>& uy, const std::vector<float>& uz,
                              const std::vector<std::uint8_t>& flags) {
    SolidField solid;
    solid.fraction = eps.data();
    solid.velocity[0] = ux.data();
    solid.velocity[1] = uy.data();
    solid.velocity[2] = uz.data();
    solid.flags = flags.data();
    return solid;
}

} // namespace tabletsim::lbm
