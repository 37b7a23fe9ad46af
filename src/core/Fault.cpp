#include "Fault.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace tabletsim {

void faultPoint(std::string_view name) {
    static const char* at = std::getenv("TABLETSIM_FAULT_AT");
    if (!at || name != at) return;
    static int remaining = [] {
        const char* n = std::getenv("TABLETSIM_FAULT_COUNT");
        return n ? std::atoi(n) : 1;
    }();
    if (--remaining > 0) return;
    std::fprintf(stderr, "tabletsim: injected fault at %s\n", std::string(name).c_str());
    std::_Exit(86);  // no destructors, no flushing: like SIGKILL
}

} // namespace tabletsim
