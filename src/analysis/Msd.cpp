#include "Msd.h"

#include "Distributions.h"
#include "core/Error.h"

#include <cmath>

namespace tabletsim::analysis {

namespace {

using Matrix = std::vector<std::vector<double>>;

// Sample covariance of the units over the given points.
Matrix covariance(const Profile& p, const std::vector<std::size_t>& idx) {
    const std::size_t m = idx.size(), n = p.units();
    Matrix s(m, std::vector<double>(m, 0.0));
    for (std::size_t a = 0; a < m; ++a)
        for (std::size_t b = 0; b < m; ++b) {
            const double ma = p.mean(idx[a]), mb = p.mean(idx[b]);
            for (std::size_t u = 0; u < n; ++u) s[a][b] += (p.released[u][idx[a]] - ma) * (p.released[u][idx[b]] - mb);
            s[a][b] /= double(n - 1);
        }
    return s;
}

// x^T S^-1 x by Cholesky; a singular S (identical units, too few units) is an error.
double quadraticForm(const Matrix& S, const std::vector<double>& x) {
    const std::size_t m = x.size();
    Matrix L(m, std::vector<double>(m, 0.0));
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j <= i; ++j) {
            double s = S[i][j];
            for (std::size_t k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
            if (i == j) {
                if (s <= 1e-12 * (std::abs(S[i][i]) + 1e-300))
                    throw InputError("MSD: the pooled covariance of the units is singular (too few units or no spread)");
                L[i][i] = std::sqrt(s);
            } else L[i][j] = s / L[j][j];
        }
    std::vector<double> y(m);
    for (std::size_t i = 0; i < m; ++i) {
        double s = x[i];
        for (std::size_t k = 0; k < i; ++k) s -= L[i][k] * y[k];
        y[i] = s / L[i][i];
    }
    double q = 0.0;
    for (double v : y) q += v * v;
    return q;
}

} // namespace

MsdResult msd(const Profile& ref, const Profile& test, const Comparison& c, double limitPerPoint, double level) {
    MsdResult r;
    r.points = c.time_min.size();
    r.unitsRef = ref.units();
    r.unitsTest = test.units();
    const double nr = double(r.unitsRef), nt = double(r.unitsTest), p = double(r.points);
    if (!ref.replicates || !test.replicates || nr + nt - p - 1.0 < 1.0 || r.points == 0)
        throw InputError("MSD needs replicate units, more in all than time points + 1 (" + std::to_string(r.unitsRef) +
                         " + " + std::to_string(r.unitsTest) + " units, " + std::to_string(r.points) + " points)");
    const Matrix sr = covariance(ref, c.refIndex), st = covariance(test, c.testIndex);
    Matrix s = sr;
    for (std::size_t a = 0; a < r.points; ++a)
        for (std::size_t b = 0; b < r.points; ++b) s[a][b] = ((nr - 1.0) * sr[a][b] + (nt - 1.0) * st[a][b]) / (nr + nt - 2.0);
    std::vector<double> d(r.points), g(r.points, limitPerPoint);
    for (std::size_t k = 0; k < r.points; ++k) d[k] = c.testMean[k] - c.refMean[k];
    r.distance = std::sqrt(quadraticForm(s, d));
    r.limit = std::sqrt(quadraticForm(s, g));
    // Hotelling T^2 region: K (x - d)^T S^-1 (x - d) <= F(p, nr+nt-p-1); the farthest point from the
    // origin in S^-1 metric lies sqrt(F/K) beyond d (Tsong et al. 1996).
    r.k = nr * nt / (nr + nt) * (nr + nt - p - 1.0) / ((nr + nt - 2.0) * p);
    r.fCritical = fQuantile(level, p, nr + nt - p - 1.0);
    r.upperBound = r.distance + std::sqrt(r.fCritical / r.k);
    return r;
}

} // namespace tabletsim::analysis
