#include "Distributions.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tabletsim::analysis {

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normalQuantile(double p) {
    if (!(p > 0.0 && p < 1.0)) throw std::domain_error("normalQuantile: p must lie in (0, 1)");
    // Bisection to a bracket, then Newton on erfc: erfc is exact to a few ulp, so is the result.
    double lo = -40.0, hi = 40.0;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (normalCdf(mid) < p ? lo : hi) = mid;
    }
    double z = 0.5 * (lo + hi);
    for (int i = 0; i < 3; ++i) {
        const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
        if (pdf <= 0.0) break;
        z -= (normalCdf(z) - p) / pdf;
    }
    return z;
}

namespace {
// Continued fraction for I_x(a, b), DLMF 8.17.22, evaluated with the modified Lentz method.
double betaFraction(double x, double a, double b) {
    const double tiny = 1e-300;
    double f = 1.0, c = 1.0, d = 0.0;
    for (int m = 0; m <= 10000; ++m) {
        for (int half = 0; half < 2; ++half) {
            double num;
            if (m == 0 && half == 0) num = 1.0;
            else if (half == 0) num = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
            else num = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
            d = 1.0 + num * d;
            d = std::abs(d) < tiny ? tiny : d;
            c = 1.0 + num / c;
            c = std::abs(c) < tiny ? tiny : c;
            d = 1.0 / d;
            const double delta = c * d;
            f *= delta;
            if (std::abs(delta - 1.0) < 1e-16 && !(m == 0 && half == 0)) return f - 1.0;
        }
    }
    return f - 1.0;
}
} // namespace

double regularizedBeta(double x, double a, double b) {
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    // The fraction converges fast for x < (a+1)/(a+b+2); use the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) otherwise.
    if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - regularizedBeta(1.0 - x, b, a);
    const double logFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    return std::exp(logFront) / a * betaFraction(x, a, b);
}

double fQuantile(double p, double d1, double d2) {
    if (!(p > 0.0 && p < 1.0)) throw std::domain_error("fQuantile: p must lie in (0, 1)");
    // P(F <= f) = I_u(d1/2, d2/2) with u = d1 f / (d1 f + d2); bisect on u, which is bounded.
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200 && hi - lo > 4 * std::numeric_limits<double>::epsilon(); ++i) {
        const double mid = 0.5 * (lo + hi);
        (regularizedBeta(mid, 0.5 * d1, 0.5 * d2) < p ? lo : hi) = mid;
    }
    const double u = 0.5 * (lo + hi);
    return d2 * u / (d1 * (1.0 - u));
}

} // namespace tabletsim::analysis
