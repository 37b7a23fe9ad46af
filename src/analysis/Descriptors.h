#pragma once
// Model-independent descriptors of one (mean) profile.
#include <vector>

namespace tabletsim::analysis {

// Mean dissolution time, Costa & Sousa Lobo 2001 eq. 17: sum(t_mid,j dM_j) / sum(dM_j) over the
// sampling intervals, the profile starting from 0 % at t = 0 when its first point is later. Minutes.
double meanDissolutionTime(const std::vector<double>& time_min, const std::vector<double>& released);

// Dissolution efficiency, Khan 1975 (J. Pharm. Pharmacol. 27:48): the area under the curve up to
// `upTo_min` (trapezoids, from 0 % at t = 0) as % of the rectangle of 100 % release; upTo_min <= 0
// means the last time.
double dissolutionEfficiency(const std::vector<double>& time_min, const std::vector<double>& released,
                             double upTo_min = 0.0);

} // namespace tabletsim::analysis
