#pragma once
// The measured stability map (etc/stabilityMap.yaml, made by bench/lbmStability, shown in
// docs/stability.md): the smallest τ₀ − ½ each collision operator survived at each Mach
// number. checkCase refuses a case outside it and says what to change.
#include "FluidSettings.h"
#include "core/Dict.h"

#include <map>
#include <string>
#include <vector>

namespace tabletsim::lbm {

struct StabilityMap {
    std::string source;                               // how the rows without LES were measured
    std::vector<double> mach;                         // measured Mach numbers, ascending
    std::map<std::string, std::vector<double>> plain; // operator → smallest stable τ₀ − ½ per Mach
    double lesSmagorinsky = 0;                        // C_s the LES rows were measured with
    std::map<std::string, std::vector<double>> les;   // with Smagorinsky ≥ lesSmagorinsky
    std::string lesSource;                            // the runs that back the LES rows
};

StabilityMap readStabilityMap(const Dict& map);

struct StabilityVerdict {
    bool stable = true;
    double limit = 0;    // smallest stable τ₀ − ½ at this Mach number (0 when unmeasured)
    std::string message; // why not, and which parameter to change
};

// The verdict for a run at τ₀ − ½ and Ma with the settings' operator and LES.
StabilityVerdict judgeStability(const StabilityMap& map, const FluidSettings& fluid, double tauMinusHalf, double mach);

} // namespace tabletsim::lbm
