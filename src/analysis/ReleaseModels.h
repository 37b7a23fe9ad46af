#pragma once
// Release models F(t) (% released, t in minutes), after Costa & Sousa Lobo 2001 (Eur. J. Pharm. Sci.
// 13:123) and DDSolver (Zhang et al. 2010, AAPS J. 12:263). One class each, chosen by name.
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace tabletsim::analysis {

class ReleaseModel {
public:
    virtual ~ReleaseModel() = default;
    virtual std::string name() const = 0;                     // the -fit name, e.g. "first-order"
    virtual std::string formula() const = 0;
    virtual std::vector<std::string> parameters() const = 0;  // names with units
    virtual double released(double t_min, const std::vector<double>& p) const = 0;
    virtual std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const = 0;
    // Points above this % are left out of the fit (Korsmeyer-Peppas holds up to 60 %).
    virtual double fitsUpTo_pct() const { return std::numeric_limits<double>::infinity(); }
};

// The model called `name`; an unknown name is an InputError listing the known ones.
const ReleaseModel& releaseModel(const std::string& name);
std::vector<std::string> releaseModelNames();

} // namespace tabletsim::analysis
