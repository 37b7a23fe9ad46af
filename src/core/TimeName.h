#pragma once
// Time folder names from physical seconds, as OpenFOAM writes them: general format with 6
// significant digits, more when two times would otherwise share a name.
#include <optional>
#include <string>
#include <vector>

namespace tabletsim {

constexpr int defaultTimePrecision = 6;

std::string timeName(double t, int precision = defaultTimePrecision);

// The smallest precision >= `precision` at which `t` gets a name of its own among `others`
// (and reads back closer to t than to any of them).
int distinctTimePrecision(double t, const std::vector<double>& others, int precision = defaultTimePrecision);

// The time a folder name stands for, if the whole name is a number ("0.5", "1e-05").
std::optional<double> parseTimeName(const std::string& name);

} // namespace tabletsim
