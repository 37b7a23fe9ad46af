#pragma once
// f1 and f2 with the conditions of a regulator's rule set (DESIGN.md §7; docs/profiles.md lists
// each rule with its source).
#include "Profile.h"

#include <string>
#include <vector>

namespace tabletsim::analysis {

// Moore & Flanner 1996 (Pharm. Tech. 20:64), FDA 1997 guidance §V.B.1:
//   f1 = 100 * sum|R_t - T_t| / sum R_t,   f2 = 50 log10(100 / sqrt(1 + mean (R_t - T_t)^2)).
double f1(const std::vector<double>& reference, const std::vector<double>& test);
double f2(const std::vector<double>& reference, const std::vector<double>& test);
// The "expected f2" of Ma et al. 2000 (J. Biopharm. Stat. 10:229) used by bootf2: the mean squared
// difference plus the variance of the means, sum (S_T^2 + S_R^2) / n at each point.
double expectedF2(const Profile& reference, const Profile& test, const std::vector<std::size_t>& refIndex,
                  const std::vector<std::size_t>& testIndex);

struct RuleSet {
    std::string name;
    std::string source;
    enum class Cutoff { both, any, reference } cutoff; // whose mean >= 85 % ends the points used
    double earlyUpTo_min;                              // CV limit 20 % up to here (and the first point)
    std::size_t minTimePoints = 3;
    std::size_t minUnits = 12;
    double cvEarlyMax = 20.0, cvLaterMax = 10.0;
    double rapid_pct = 85.0, rapidWithin_min = 15.0;   // "very rapidly dissolving": f2 not needed
};

const RuleSet& ruleSet(const std::string& name); // fda, ema, who; unknown names list the valid ones
std::vector<std::string> ruleSetNames();

// One rule of the rule set, applied or violated: `rule` is its name (timeZero, sameTimes, cutoff85,
// minTimePoints, minUnits, cvEarly, cvLater, rapidDissolution).
// The last point to use under the 85 % cut-off, given the means at the candidate points.
std::size_t cutoffIndex(RuleSet::Cutoff cutoff, const std::vector<double>& refMean, const std::vector<double>& testMean);

struct RuleFinding {
    std::string rule;
    bool violation;      // true: f2 is not valid evidence; false: a point was dropped, or a note
    std::string message;
};

struct Comparison {
    std::string ruleSet;
    std::vector<double> time_min;                    // the points f1 and f2 use
    std::vector<std::size_t> refIndex, testIndex;    // those points in each profile
    std::vector<std::size_t> refBeforeCutoff, testBeforeCutoff; // the points before the 85 % cut-off
    RuleSet::Cutoff cutoff = RuleSet::Cutoff::both;
    std::vector<double> refMean, testMean;
    std::vector<RuleFinding> findings;
    bool rapid = false;                              // similar without f2
    double f1 = 0.0, f2 = 0.0;
    bool f2Valid() const;                            // no violation among the findings
    bool similar() const { return rapid || (f2Valid() && f2 >= 50.0); }
    bool has(const std::string& rule) const;
};

// Compares `test` with `reference` under `rules`. Different time grids are an InputError unless
// `commonPoints`, which uses the times both have.
Comparison compare(const Profile& reference, const Profile& test, const RuleSet& rules, bool commonPoints);

} // namespace tabletsim::analysis
