#pragma once
// Small text helpers shared by the io writers (CSV, .pvd, .pvti); exact numbers are
// core/NumberText.h.
#include <string>
#include <string_view>

namespace tabletsim::io {

// Escapes &, <, >, " and ' for use inside an XML attribute value.
std::string xmlEscape(std::string_view text);

} // namespace tabletsim::io
