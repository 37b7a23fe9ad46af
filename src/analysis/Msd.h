#pragma once
// Multivariate statistical distance (Tsong et al. 1996, Drug Inf. J. 30:1105; FDA 1997 guidance
// Appendix B), for profiles where f2 does not apply (high unit-to-unit variability).
#include "Similarity.h"

#include <vector>

namespace tabletsim::analysis {

struct MsdResult {
    std::size_t points = 0, unitsRef = 0, unitsTest = 0;
    double distance = 0.0;       // Mahalanobis distance of the mean difference, pooled covariance
    double upperBound = 0.0;     // largest distance in the 90 % Hotelling T^2 confidence region
    double limit = 0.0;          // distance of a difference of `limitPerPoint` % at every point
    double fCritical = 0.0, k = 0.0;
    bool similar() const { return upperBound <= limit; }
};

// `limitPerPoint`: the largest acceptable mean difference (percentage points), 10 by default as in
// Tsong et al. 1996. Throws InputError when there are too few units for the covariance.
MsdResult msd(const Profile& reference, const Profile& test, const Comparison& comparison,
              double limitPerPoint = 10.0, double level = 0.90);

} // namespace tabletsim::analysis
