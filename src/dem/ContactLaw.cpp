#include "ContactLaw.h"

#include "core/Error.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace tabletsim::dem {

namespace {

const std::vector<std::unique_ptr<ContactLaw>>& registry() {
    // A new model is one file and one line here.
    static const std::vector<std::unique_ptr<ContactLaw>> laws = [] {
        std::vector<std::unique_ptr<ContactLaw>> v;
        v.push_back(makeEepaContact());
        v.push_back(makeHertzContact());
        v.push_back(makeHookeHysteresisContact());
        return v;
    }();
    return laws;
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

} // namespace

const ContactLaw& contactLaw(const std::string& name) {
    for (const auto& law : registry())
        if (law->name() == name) return *law;
    std::string known;
    for (const auto& n : contactLawNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown contact model '" + name + "'; known models: " + known);
}

std::vector<std::string> contactLawNames() {
    std::vector<std::string> names;
    for (const auto& law : registry()) names.push_back(law->name());
    return names;
}

std::string pairProperty(const std::string& id, const std::string& property, const PairTable& table) {
    std::string s =
        "fix " + id + " all property/global " + property + " peratomtypepair " + std::to_string(table.size());
    for (const auto& row : table)
        for (double v : row) s += " " + number(v);
    return s;
}

std::string pairProperty(const std::string& id, const std::string& property, int types, double value) {
    return pairProperty(id, property, PairTable(types, std::vector<double>(types, value)));
}

std::string scalarProperty(const std::string& id, const std::string& property, double value) {
    return "fix " + id + " all property/global " + property + " scalar " + number(value);
}

double effectiveModulus(double youngsModulus, double poissonRatio) {
    return youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio));
}

double rayleighTime(double radius, double density, double youngsModulus, double poissonRatio) {
    // Rayleigh-wave time across a sphere (e.g. Li et al. 2005), LIGGGHTS' check/timestep/gran.
    const double shearModulus = youngsModulus / (2.0 * (1.0 + poissonRatio));
    return std::numbers::pi * radius * std::sqrt(density / shearModulus) / (0.1631 * poissonRatio + 0.8766);
}

} // namespace tabletsim::dem
