#pragma once
// The solid weight B of a partly covered PSM cell (StreamCollide.h, solidWeight): Noble &
// Torczynski's with the molecular τ₀ (the default), the same with each cell's τ including the LES
// eddy viscosity, or B = ε. fluid.yaml psm.weighting, for the sensitivity studies
// (docs/validation.md).
#include <array>
#include <string_view>

namespace tabletsim::lbm {

enum class SolidWeighting { nobleTorczynski, localTau, volumeFraction };

// The dictionary names, in the enum's order.
constexpr std::array<std::string_view, 3> solidWeightingNames{"nobleTorczynski", "localTau", "volumeFraction"};

} // namespace tabletsim::lbm
