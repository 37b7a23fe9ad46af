#include "Descriptors.h"

#include "core/Error.h"

#include <algorithm>

namespace tabletsim::analysis {

namespace {
// The profile with (0, 0) in front when it starts later.
void fromOrigin(const std::vector<double>& t, const std::vector<double>& F, std::vector<double>& tt, std::vector<double>& FF) {
    tt = t;
    FF = F;
    if (tt.empty() || tt.front() > 0.0) {
        tt.insert(tt.begin(), 0.0);
        FF.insert(FF.begin(), 0.0);
    }
}
} // namespace

double meanDissolutionTime(const std::vector<double>& t, const std::vector<double>& F) {
    std::vector<double> tt, FF;
    fromOrigin(t, F, tt, FF);
    double num = 0.0, den = 0.0;
    for (std::size_t j = 1; j < tt.size(); ++j) {
        const double dM = FF[j] - FF[j - 1];
        num += 0.5 * (tt[j] + tt[j - 1]) * dM;
        den += dM;
    }
    if (den <= 0.0) throw InputError("mean dissolution time: the profile releases nothing");
    return num / den;
}

double dissolutionEfficiency(const std::vector<double>& t, const std::vector<double>& F, double upTo) {
    std::vector<double> tt, FF;
    fromOrigin(t, F, tt, FF);
    const double end = upTo > 0.0 ? upTo : tt.back();
    if (end > tt.back() + 1e-9) throw InputError("dissolution efficiency: the profile ends before " + std::to_string(end) + " min");
    double area = 0.0;
    for (std::size_t j = 1; j < tt.size() && tt[j - 1] < end; ++j) {
        const double t1 = std::min(tt[j], end);
        const double F1 = FF[j - 1] + (FF[j] - FF[j - 1]) * (t1 - tt[j - 1]) / (tt[j] - tt[j - 1]);
        area += 0.5 * (FF[j - 1] + F1) * (t1 - tt[j - 1]);
    }
    return 100.0 * area / (100.0 * end);
}

} // namespace tabletsim::analysis
