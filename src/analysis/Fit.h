#pragma once
// Least-squares fit of a release model (Levenberg-Marquardt; Marquardt 1963, SIAM J. Appl. Math.
// 11:431) with asymptotic standard errors, adjusted R^2 and AIC as DDSolver reports them.
#include "ReleaseModels.h"

#include <string>
#include <vector>

namespace tabletsim::analysis {

struct FitResult {
    std::string model;
    std::vector<std::string> names;
    std::vector<double> values, standardErrors; // SE = sqrt(diag(s^2 (J^T J)^-1)), s^2 = SSE/(n-p)
    std::vector<double> time_min, released;     // the points fitted
    double sse = 0.0;
    double rSquared = 0.0, adjustedRSquared = 0.0; // 1 - SSE/SST; 1 - (1-R^2)(n-1)/(n-p)
    double aic = 0.0;                              // n ln(SSE) + 2p (Yamaoka et al. 1978)
    int iterations = 0;
    bool converged = false;
};

// Fits `model` to (t, F); points at t = 0 and above the model's range are left out. Throws
// InputError when fewer points remain than the model has parameters.
FitResult fitModel(const ReleaseModel& model, const std::vector<double>& time_min, const std::vector<double>& released);

} // namespace tabletsim::analysis
