#include "TimeName.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace tabletsim {

std::string timeName(double t, int precision) {
    if (t == 0.0) t = 0.0; // no "-0"
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, t);
    return buf;
}

int distinctTimePrecision(double t, const std::vector<double>& others, int precision) {
    for (int p = precision; p < 17; ++p) {
        const std::string name = timeName(t, p);
        bool clash = false;
        for (double o : others)
            if (o != t && timeName(o, p) == name) {
                clash = true;
                break;
            }
        if (!clash) return p;
    }
    return 17;
}

std::optional<double> parseTimeName(const std::string& name) {
    if (name.empty() || name.front() == '+' || name.front() == ' ') return std::nullopt;
    double v = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), v);
    if (ec != std::errc() || end != name.data() + name.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

} // namespace tabletsim
