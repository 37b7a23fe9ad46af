#pragma once
// Bootstrap f2 for replicate units (Shah et al. 1998, Pharm. Res. 15:889): whole unit profiles are
// resampled with replacement within the reference and within the test, f2 recomputed on the time
// points of the comparison; percentile and BCa intervals (Efron & Tibshirani 1993, ch. 13-14).
#include "Similarity.h"

#include <cstdint>
#include <vector>

namespace tabletsim::analysis {

enum class F2Estimator { estimated, expected }; // f2 of the means; Ma et al. 2000 expected f2

struct BootstrapOptions {
    int resamples = 1000;
    std::uint64_t seed = 1;
    double level = 0.90;
    F2Estimator estimator = F2Estimator::estimated;
    // Apply the 85 % cut-off to each resample's means, as bootf2 does; otherwise (Shah et al.
    // 1998) every resample uses the points of the comparison.
    bool reselectPoints = false;
};

struct BootstrapF2 {
    int resamples = 0;
    std::uint64_t seed = 0;
    double level = 0.0;
    F2Estimator estimator = F2Estimator::estimated;
    double f2 = 0.0;                   // on the original units
    double mean = 0.0, median = 0.0, sd = 0.0;
    double percentileLower = 0.0, percentileUpper = 0.0;
    double bcaLower = 0.0, bcaUpper = 0.0;
    double biasCorrection = 0.0, acceleration = 0.0; // z0 and a of the BCa interval
    std::vector<double> samples;       // the resampled f2, in drawing order
};

// The same seed gives the same samples bit for bit on any platform: the generator is mt19937_64
// (defined by the C++ standard) and indices are drawn without std::uniform_int_distribution.
BootstrapF2 bootstrapF2(const Profile& reference, const Profile& test, const Comparison& comparison,
                        const BootstrapOptions& options);

// Type 7 sample quantile (linear interpolation, R's default) of sorted values.
double quantileSorted(const std::vector<double>& sorted, double p);

} // namespace tabletsim::analysis
