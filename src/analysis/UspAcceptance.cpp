#include "UspAcceptance.h"

#include "core/Error.h"

#include <algorithm>
#include <charconv>
#include <functional>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace tabletsim::analysis {

namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

double meanOf(const std::vector<double>& v, std::size_t n) {
    return std::accumulate(v.begin(), v.begin() + std::ptrdiff_t(n), 0.0) / double(n);
}

// Runs the stages in order: stop at the first pass, or where the units run out.
AcceptanceResult runStages(const std::vector<std::pair<std::string, std::size_t>>& stages, std::size_t given,
                           const std::function<std::string(std::size_t)>& failure) {
    AcceptanceResult r;
    for (const auto& [name, need] : stages) {
        StageResult s;
        s.stage = name;
        s.units = need;
        if (given < need) {
            s.reason = name + " needs " + std::to_string(need) + " units, " + std::to_string(given) + " given";
            r.stages.push_back(s);
            r.verdict = "fails " + r.stages[r.stages.size() - 2].stage + "; " + s.reason;
            return r;
        }
        s.tested = true;
        s.reason = failure(need);
        s.passed = s.reason.empty();
        r.stages.push_back(s);
        if (s.passed) {
            r.passed = true;
            r.verdict = "passes at " + name;
            return r;
        }
    }
    r.verdict = "fails " + r.stages.back().stage;
    return r;
}

} // namespace

AcceptanceResult immediateRelease(const std::vector<double>& u, double Q) {
    if (u.size() < 6) throw InputError("USP <711> S1 needs 6 units, the profile has " + std::to_string(u.size()));
    return runStages({{"S1", 6}, {"S2", 12}, {"S3", 24}}, u.size(), [&](std::size_t n) -> std::string {
        const auto begin = u.begin(), end = u.begin() + std::ptrdiff_t(n);
        const double m = meanOf(u, n);
        if (n == 6) {
            const auto low = std::count_if(begin, end, [&](double v) { return v < Q + 5.0; });
            return low ? std::to_string(low) + " of 6 units below Q+5 = " + fmt(Q + 5.0) + " %" : "";
        }
        if (m < Q) return "mean " + fmt(m) + " % below Q = " + fmt(Q) + " %";
        const auto below15 = std::count_if(begin, end, [&](double v) { return v < Q - 15.0; });
        if (n == 12) return below15 ? std::to_string(below15) + " units below Q-15 = " + fmt(Q - 15.0) + " %" : "";
        const auto below25 = std::count_if(begin, end, [&](double v) { return v < Q - 25.0; });
        if (below15 > 2) return std::to_string(below15) + " units below Q-15 (at most 2)";
        return below25 ? std::to_string(below25) + " units below Q-25 = " + fmt(Q - 25.0) + " %" : "";
    });
}

std::vector<ErLimit> parseErLimits(const std::string& spec) {
    std::vector<ErLimit> limits;
    std::stringstream in(spec);
    std::string item;
    const auto num = [&](const std::string& s) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size())
            throw InputError("-er '" + spec + "': '" + s + "' is not a number; expected TIME:LOW-HIGH,...,TIME:LOW");
        return v;
    };
    while (std::getline(in, item, ',')) {
        const auto colon = item.find(':');
        if (colon == std::string::npos) throw InputError("-er '" + spec + "': '" + item + "' lacks TIME:");
        const std::string range = item.substr(colon + 1);
        const auto dash = range.find('-');
        ErLimit l{num(item.substr(0, colon)), 0.0, std::numeric_limits<double>::infinity()};
        if (dash == std::string::npos) l.lower = num(range);
        else {
            l.lower = num(range.substr(0, dash));
            l.upper = num(range.substr(dash + 1));
        }
        limits.push_back(l);
    }
    if (limits.empty()) throw InputError("-er: no limits given");
    for (std::size_t k = 1; k < limits.size(); ++k)
        if (limits[k].time_min <= limits[k - 1].time_min) throw InputError("-er '" + spec + "': times must increase");
    return limits;
}

AcceptanceResult extendedRelease(const std::vector<ErLimit>& limits, const std::vector<std::vector<double>>& at) {
    const std::size_t given = at.empty() ? 0 : at[0].size();
    if (given < 6) throw InputError("USP <711> L1 needs 6 units, the profile has " + std::to_string(given));
    // How far a value lies outside a range, in % of label claim (0 inside).
    const auto outside = [](const ErLimit& l, double v) { return std::max({l.lower - v, v - l.upper, 0.0}); };
    return runStages({{"L1", 6}, {"L2", 12}, {"L3", 24}}, given, [&](std::size_t n) -> std::string {
        for (std::size_t k = 0; k < limits.size(); ++k) {
            const auto& l = limits[k];
            const std::vector<double> v(at[k].begin(), at[k].begin() + std::ptrdiff_t(n));
            const std::string where = " at " + fmt(l.time_min) + " min";
            if (n == 6) {
                for (double x : v)
                    if (outside(l, x) > 0.0) return "a unit (" + fmt(x) + " %) outside the range" + where;
                continue;
            }
            const double m = meanOf(v, n);
            if (outside(l, m) > 0.0) return "mean " + fmt(m) + " % outside the range" + where;
            const auto beyond10 = std::count_if(v.begin(), v.end(), [&](double x) { return outside(l, x) > 10.0; });
            if (n == 12 && beyond10 > 0) return std::to_string(beyond10) + " units more than 10 % outside" + where;
            if (n == 24) {
                if (beyond10 > 2) return std::to_string(beyond10) + " units more than 10 % outside (at most 2)" + where;
                const auto beyond20 = std::count_if(v.begin(), v.end(), [&](double x) { return outside(l, x) > 20.0; });
                if (beyond20 > 0) return std::to_string(beyond20) + " units more than 20 % outside" + where;
            }
        }
        return "";
    });
}

} // namespace tabletsim::analysis
