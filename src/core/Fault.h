#pragma once
// Fault injection for tests of crash safety: a run started with TABLETSIM_FAULT_AT=<point>
// dies (as a kill would) the n-th time it passes that point (TABLETSIM_FAULT_COUNT, default 1).
#include <string_view>

namespace tabletsim {

void faultPoint(std::string_view name);

} // namespace tabletsim
