#pragma once
// Small text helpers shared by the io writers (CSV, .pvd, .pvti).
#include <string>
#include <string_view>

namespace tabletsim::io {

// Shortest text that reads back to the same double (std::to_chars), so times in a .pvd and
// values in a CSV survive a restart exactly; "nan"/"inf"/"-inf" for non-finite values.
std::string toText(double value);

// Escapes &, <, >, " and ' for use inside an XML attribute value.
std::string xmlEscape(std::string_view text);

} // namespace tabletsim::io
