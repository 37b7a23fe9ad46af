#pragma once
// Numbers as text that reads back to the same double (std::to_chars, shortest form), so times
// in a .pvd, values in a CSV and figures in a report survive a round trip exactly.
#include <string>

namespace tabletsim {

// "nan", "inf" and "-inf" for values that are not finite.
std::string exactText(double value);

} // namespace tabletsim
