#pragma once
// A dissolution profile: % of label claim released against time, one column per unit (vessel) of a
// laboratory run, or for a simulated run the samplings it writes (sampling zone, vessel mean).
// The CSV format is in docs/profiles.md.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tabletsim::analysis {

struct Profile {
    std::string source;                              // the file as given, for messages
    std::string name;                                // metadata "name", else the file stem
    std::map<std::string, std::string> metadata;     // "# key: value" lines before the header
    std::vector<double> time_min;                    // strictly increasing, minutes
    std::vector<std::string> columns;                // unit (vessel) names
    std::vector<std::vector<double>> released;       // [column][time], % of label claim
    bool replicates = true;                          // columns are units; false: one simulated run

    std::size_t times() const { return time_min.size(); }
    std::size_t units() const { return columns.size(); }
    std::vector<double> unitValues(std::size_t timeIndex) const;
    double mean(std::size_t timeIndex) const;
    double sd(std::size_t timeIndex) const;          // sample standard deviation (n - 1)
    double cv(std::size_t timeIndex) const;          // % (sd / mean); 0 for a single column
    std::vector<double> meanProfile() const;
};

struct ReadOptions {
    std::optional<std::string> column;               // simulated profiles: which sampling (default first)
    std::optional<double> sampleVolume_mL;           // over the metadata's sampleVolume_mL
    std::optional<double> mediumVolume_mL;           // over the metadata's mediumVolume_mL
    std::optional<bool> mediumReplaced;              // over the metadata's mediumReplaced
};

// Reads a profile CSV. Throws InputError "FILE:LINE: error: ..." for anything it cannot use.
Profile readProfile(const std::filesystem::path& file, const ReadOptions& options = {});

// Corrects each column for the drug removed with the samples before it (mass balance): with
// the withdrawn volume replaced by fresh medium,
//   P_n' = P_n + (v/V) * sum_{j<n} P_j,
// without replacement the vessel holds V - (n-1) v at sample n, so
//   P_n' = P_n * (V - (n-1) v) / V + (v/V) * sum_{j<n} P_j,
// where P_j is the % computed with the nominal volume V (the usual laboratory report).
void correctForWithdrawal(Profile& profile, double sampleVolume_mL, double mediumVolume_mL, bool replaced);

// The time unit named in a time column header, as minutes per unit: "time_min" 1, "time_s"
// 1/60, "time [h]" 60; a header without a unit means minutes. Unknown units throw.
double minutesPerUnit(const std::string& header, const std::string& where);

} // namespace tabletsim::analysis
