#pragma once
// USP <711> Dissolution acceptance: Acceptance Table 1 (immediate release, S1-S3 at Q) and
// Acceptance Table 2 (extended release, L1-L3 against ranges at several times). Values in % of
// the label claim; units are taken in file order (the first 6 for S1/L1, 12 for S2/L2, 24 for S3/L3).
#include <optional>
#include <string>
#include <vector>

namespace tabletsim::analysis {

struct StageResult {
    std::string stage;   // "S1", "L2", ...
    std::size_t units;   // units the stage needs
    bool tested = false; // enough units to test it
    bool passed = false;
    std::string reason;  // what failed, or why it was not tested
};

struct AcceptanceResult {
    std::vector<StageResult> stages; // in order, up to the first pass or the first untestable stage
    std::string verdict;             // "passes at S1", "fails S3", "fails S1; S2 needs 12 units, 6 given"
    bool passed = false;
};

// Immediate release at one time: `units` are the released % of each unit at that time.
AcceptanceResult immediateRelease(const std::vector<double>& units, double Q);

// Extended release: at each time a range [lower, upper] (upper = +inf for the last, "not less
// than"); unitsAtTimes[k] are the units' values at time k.
struct ErLimit {
    double time_min;
    double lower, upper;
};
std::vector<ErLimit> parseErLimits(const std::string& spec); // "1:20-40,4:45-70,8:80"
AcceptanceResult extendedRelease(const std::vector<ErLimit>& limits, const std::vector<std::vector<double>>& unitsAtTimes);

} // namespace tabletsim::analysis
