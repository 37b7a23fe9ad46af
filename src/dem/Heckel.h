#pragma once
// Heckel analysis of the loading branch: ln(1/(1 − D)) = K·P + A with D the solid fraction
// and P the punch pressure; the yield pressure is 1/K (Heckel 1961).
#include <cstddef>
#include <string>
#include <vector>

namespace tabletsim::dem {

struct HeckelFit {
    double slope = 0;         // K, 1/MPa
    double intercept = 0;     // A
    double yieldPressure = 0; // MPa, 1/K
    double r2 = 0;
    double pressureLow = 0, pressureHigh = 0; // MPa, the fitted range
    std::size_t points = 0;
};

// The rule for the linear part: of all runs of consecutive loading points that span half of
// the points (P > 0), the one whose straight line has the highest R². Needs 6 points.
HeckelFit fitHeckel(const std::vector<double>& pressure_MPa, const std::vector<double>& solidFraction);
inline const char* heckelRule() {
    return "the run of consecutive loading samples (P > 0) holding half of them with the highest R^2 of a straight "
           "line";
}

} // namespace tabletsim::dem
