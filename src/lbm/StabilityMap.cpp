#include "StabilityMap.h"

#include <cstdio>

namespace tabletsim::lbm {

namespace {

std::map<std::string, std::vector<double>> readRows(const Dict& d, std::size_t count) {
    std::map<std::string, std::vector<double>> rows;
    for (const auto& op : collisionModels()) rows[op] = d.numbers(op, Range{0.0, 1.0, true, false}, count, count);
    return rows;
}

std::string sci(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2g", v);
    return b;
}

} // namespace

StabilityMap readStabilityMap(const Dict& d) {
    StabilityMap m;
    m.source = d.text("source");
    m.mach = d.numbers("mach", Range::positive(), 1);
    for (std::size_t i = 1; i < m.mach.size(); ++i)
        if (m.mach[i] <= m.mach[i - 1]) d.fail("mach", "Mach numbers must increase");
    m.plain = readRows(d.sub("minTauMinusHalf"), m.mach.size());
    const Dict les = d.sub("withSmagorinsky");
    m.lesSmagorinsky = les.number("smagorinskyConstant", Range::positive());
    m.lesSource = les.text("source");
    m.les = readRows(les.sub("minTauMinusHalf"), m.mach.size());
    return m;
}

StabilityVerdict judgeStability(const StabilityMap& map, const FluidSettings& f, double tauMinusHalf, double mach) {
    StabilityVerdict v;
    // Between measured Mach numbers the next higher one is the conservative choice.
    std::size_t column = 0;
    while (column < map.mach.size() && map.mach[column] * (1 + 1e-4) < mach) ++column;
    if (column == map.mach.size()) {
        v.stable = false;
        v.message = "Ma = " + sci(mach) + " is above the highest measured Mach number " + sci(map.mach.back()) + " (" +
                    map.source + "): lower latticeTipVelocity in system/fluid.yaml";
        return v;
    }
    const bool les = f.les && f.smagorinskyConstant >= map.lesSmagorinsky;
    v.limit = (les ? map.les : map.plain).at(f.collision)[column];
    if (tauMinusHalf >= v.limit) return v;
    v.stable = false;
    // Name the operators that are stable here, then the lattice parameters.
    std::string alternatives;
    for (const auto& [op, row] : map.plain)
        if (tauMinusHalf >= row[column]) alternatives += (alternatives.empty() ? "" : " or ") + op;
    bool lesHelps = false;
    for (const auto& [op, row] : map.les) lesHelps |= tauMinusHalf >= row[column];
    v.message = "collision " + f.collision +
                (f.les ? " with Smagorinsky " + sci(f.smagorinskyConstant) : " without LES") +
                " at tau - 1/2 = " + sci(tauMinusHalf) + " and Ma = " + sci(mach) +
                " is outside the measured stable region (needs tau - 1/2 >= " + sci(v.limit) + "; " +
                (les ? map.lesSource : map.source) + "). Change system/fluid.yaml: ";
    std::vector<std::string> fixes;
    if (!alternatives.empty()) fixes.push_back("collision.type: " + alternatives);
    if (!les && lesHelps)
        fixes.push_back("les: {type: smagorinsky, smagorinskyConstant: " + sci(map.lesSmagorinsky) + " or more}");
    fixes.push_back(std::string(fixes.empty() ? "" : "or ") +
                    "a finer resolution.dx or a higher latticeTipVelocity (both raise tau - 1/2)");
    for (std::size_t i = 0; i < fixes.size(); ++i) v.message += (i ? ", " : "") + fixes[i];
    return v;
}

} // namespace tabletsim::lbm
