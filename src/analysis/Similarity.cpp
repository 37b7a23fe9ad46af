#include "Similarity.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tabletsim::analysis {

namespace {

std::string number(double v, int digits = 1) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(digits);
    s << v;
    return s.str();
}

std::string timeList(const std::vector<double>& t) {
    std::ostringstream s;
    for (std::size_t i = 0; i < t.size(); ++i) s << (i ? " " : "") << t[i];
    return s.str() + " min";
}

// Times closer than this (minutes) are the same sampling time: grids read from seconds and minutes.
constexpr double sameTime_min = 1e-9;

} // namespace

double f1(const std::vector<double>& r, const std::vector<double>& t) {
    double diff = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        diff += std::abs(r[i] - t[i]);
        sum += r[i];
    }
    return 100.0 * diff / sum;
}

double f2(const std::vector<double>& r, const std::vector<double>& t) {
    double s = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) s += (r[i] - t[i]) * (r[i] - t[i]);
    return 50.0 * std::log10(100.0 / std::sqrt(1.0 + s / double(r.size())));
}

double expectedF2(const Profile& ref, const Profile& test, const std::vector<std::size_t>& ri,
                  const std::vector<std::size_t>& ti) {
    double s = 0.0;
    for (std::size_t i = 0; i < ri.size(); ++i) {
        const double d = ref.mean(ri[i]) - test.mean(ti[i]);
        const double sr = ref.sd(ri[i]), st = test.sd(ti[i]);
        // Ma et al. 2000 with unequal unit counts: the variance of each mean.
        s += d * d + sr * sr / double(ref.units()) + st * st / double(test.units());
    }
    return 100.0 - 25.0 * std::log10(1.0 + s / double(ri.size()));
}

const RuleSet& ruleSet(const std::string& name) {
    // Sources: docs/profiles.md, "Rule sets".
    static const std::vector<RuleSet> sets{
        {"fda",
         "FDA, Guidance for Industry: Dissolution Testing of Immediate Release Solid Oral Dosage Forms (1997), "
         "section V.B.1 and Appendix A",
         RuleSet::Cutoff::both, 15.0},
        {"ema",
         "EMA, Guideline on the Investigation of Bioequivalence, CPMP/EWP/QWP/1401/98 Rev. 1/Corr** (2010), "
         "Appendix I",
         RuleSet::Cutoff::any, 10.0},
        {"who",
         "WHO Technical Report Series 992 (2015), Annex 7, Appendix 1 (dissolution profile comparison)",
         RuleSet::Cutoff::reference, 10.0},
    };
    for (const auto& s : sets)
        if (s.name == name) return s;
    throw InputError("unknown rule set '" + name + "'; valid: fda, ema, who");
}

std::vector<std::string> ruleSetNames() { return {"fda", "ema", "who"}; }

std::size_t cutoffIndex(RuleSet::Cutoff cutoff, const std::vector<double>& r, const std::vector<double>& t) {
    for (std::size_t k = 0; k < r.size(); ++k) {
        const bool r85 = r[k] >= 85.0, t85 = t[k] >= 85.0;
        if (cutoff == RuleSet::Cutoff::both ? (r85 && t85) : cutoff == RuleSet::Cutoff::any ? (r85 || t85) : r85) return k;
    }
    return r.empty() ? 0 : r.size() - 1;
}

bool Comparison::f2Valid() const {
    return std::none_of(findings.begin(), findings.end(), [](const RuleFinding& f) { return f.violation; });
}

bool Comparison::has(const std::string& rule) const {
    return std::any_of(findings.begin(), findings.end(), [&](const RuleFinding& f) { return f.rule == rule; });
}

Comparison compare(const Profile& ref, const Profile& test, const RuleSet& rules, bool commonPoints) {
    Comparison c;
    c.ruleSet = rules.name;
    // Pair the sampling times.
    std::vector<std::size_t> ri, ti;
    for (std::size_t i = 0, j = 0; i < ref.times() && j < test.times();) {
        const double a = ref.time_min[i], b = test.time_min[j];
        if (std::abs(a - b) <= sameTime_min) {
            ri.push_back(i++);
            ti.push_back(j++);
        } else if (a < b) ++i;
        else ++j;
    }
    if (ri.size() != ref.times() || ti.size() != test.times()) {
        if (!commonPoints)
            throw InputError(test.source + " and " + ref.source + " are sampled at different times (" +
                             timeList(test.time_min) + " against " + timeList(ref.time_min) + "): give -common-points to use the " +
                             std::to_string(ri.size()) + " times both have");
        c.findings.push_back({"sameTimes", false, "different time grids: using the " + std::to_string(ri.size()) +
                                                      " times both have (-common-points)"});
    }
    // Time zero says nothing about the difference (both are 0 %) and inflates f2.
    if (!ri.empty() && ref.time_min[ri[0]] == 0.0) {
        ri.erase(ri.begin());
        ti.erase(ti.begin());
        c.findings.push_back({"timeZero", false, "time zero excluded"});
    }
    // Very rapid dissolution: both means >= 85 % at a time <= 15 min.
    for (std::size_t k = 0; k < ri.size(); ++k)
        if (ref.time_min[ri[k]] <= rules.rapidWithin_min + sameTime_min && ref.mean(ri[k]) >= rules.rapid_pct &&
            test.mean(ti[k]) >= rules.rapid_pct) {
            c.rapid = true;
            c.findings.push_back({"rapidDissolution", false, "both >= 85 % within " + number(rules.rapidWithin_min, 0) +
                                                                 " min (at " + number(ref.time_min[ri[k]], 0) +
                                                                 " min): similar without f2"});
            break;
        }
    // The 85 % cut-off: only one point after the profiles have (mostly) dissolved.
    c.refBeforeCutoff = ri;
    c.testBeforeCutoff = ti;
    c.cutoff = rules.cutoff;
    {
        std::vector<double> rm, tm;
        for (std::size_t k = 0; k < ri.size(); ++k) {
            rm.push_back(ref.mean(ri[k]));
            tm.push_back(test.mean(ti[k]));
        }
        const std::size_t k = cutoffIndex(rules.cutoff, rm, tm);
        if (k + 1 < ri.size()) {
            std::vector<double> dropped;
            for (std::size_t m = k + 1; m < ri.size(); ++m) dropped.push_back(ref.time_min[ri[m]]);
            const char* whose = rules.cutoff == RuleSet::Cutoff::both ? "both profiles"
                                : rules.cutoff == RuleSet::Cutoff::any ? "either profile"
                                                                        : "the reference";
            c.findings.push_back({"cutoff85", false, "points after " + number(ref.time_min[ri[k]], 0) + " min (" +
                                                         whose + " >= 85 %) excluded: " + timeList(dropped)});
            ri.resize(k + 1);
            ti.resize(k + 1);
        }
    }
    if (ri.size() < rules.minTimePoints)
        c.findings.push_back({"minTimePoints", true, std::to_string(ri.size()) + " time points left, at least " +
                                                          std::to_string(rules.minTimePoints) + " needed"});
    // Unit-to-unit rules need replicate units; a mean profile is taken as given.
    for (const Profile* p : {&ref, &test}) {
        const auto& idx = p == &ref ? ri : ti;
        const std::string who = (p == &ref ? "reference " : "test ") + p->source;
        if (!p->replicates || p->units() < 2) {
            c.findings.push_back({"minUnits", false, who + ": no replicate units; unit count and CV rules not checked"});
            continue;
        }
        if (p->units() < rules.minUnits)
            c.findings.push_back({"minUnits", true, who + ": " + std::to_string(p->units()) + " units, at least " +
                                                         std::to_string(rules.minUnits) + " needed"});
        for (std::size_t k = 0; k < idx.size(); ++k) {
            const double t = p->time_min[idx[k]], cv = p->cv(idx[k]);
            const bool early = k == 0 || t <= rules.earlyUpTo_min + sameTime_min;
            const double limit = early ? rules.cvEarlyMax : rules.cvLaterMax;
            if (cv > limit)
                c.findings.push_back({early ? "cvEarly" : "cvLater", true,
                                      who + ": CV " + number(cv) + " % at " + number(t, 0) + " min exceeds " +
                                          number(limit, 0) + " %" + (early ? " (early point)" : "")});
        }
    }
    c.refIndex = ri;
    c.testIndex = ti;
    for (std::size_t k = 0; k < ri.size(); ++k) {
        c.time_min.push_back(ref.time_min[ri[k]]);
        c.refMean.push_back(ref.mean(ri[k]));
        c.testMean.push_back(test.mean(ti[k]));
    }
    if (!ri.empty()) {
        c.f1 = analysis::f1(c.refMean, c.testMean);
        c.f2 = analysis::f2(c.refMean, c.testMean);
    }
    return c;
}

} // namespace tabletsim::analysis
