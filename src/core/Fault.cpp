#include "Fault.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace tabletsim {

void faultPoint(std::string_view name) {
    // Read each time: the points are passed once per file written, never in a hot loop.
    const char* at = std::getenv("TABLETSIM_FAULT_AT");
    if (!at || name != at) return;
    static int passes = 0; // counts only passes while the fault is armed
    const char* n = std::getenv("TABLETSIM_FAULT_COUNT");
    if (++passes < (n ? std::atoi(n) : 1)) return;
    std::fprintf(stderr, "tabletsim: injected fault at %s\n", std::string(name).c_str());
    std::_Exit(86); // no destructors, no flushing: like SIGKILL
}

} // namespace tabletsim
