// EEPA, the Edinburgh elasto-plastic adhesion model (Thakur et al. 2014), as LIGGGHTS'
// `edinburgh/stiffness`: the seed's k1, k2, k_adh are absolute stiffnesses, so K_elastic = k1,
// kn2k1 = k2/k1 (UnloadingStiffness) and kn2kc = k_adh/k1. Loading follows k1·δ^n, unloading
// k2·(δ^n − δp^n), adhesion −k_adh·δ^x, plus the constant pull-off f0.
//
// The constant adhesion stiffness is LIGGGHTS' `fixKc on`, whose adhesion branch resets the
// maximum overlap to (k2 + k_adh)/(k2 − k1)·δ: right for n = 1 only. For n ≠ 1 a contact that
// was unloaded to the adhesion limit then stays at zero force however far it is pressed again
// (test TwoSphere.EepaSeedValuesReloadAfterFullUnload), so a poured bed loses its stiffness.
// For n ≠ 1 the model runs with `fixKc off` and no surface energy (k_adh = 0), which
// readDemSettings() allows only where the adhesion branch is negligible (docs/compaction.md).
#include "ContactLaw.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace tabletsim::dem {

namespace {

// Overlap at which a non-linear branch is linearised for the time step: the seed's tablets
// reach an average overlap of 10 % of the radius (seed §3.4.2).
constexpr double referenceOverlapFraction = 0.1;

class EepaContact final : public ContactLaw {
public:
    std::string name() const override { return "edinburgh"; }
    std::string liggghtsModel() const override { return "edinburgh/stiffness"; }
    std::string liggghtsSettings(const ContactModel& m) const override {
        return eepaConstantAdhesion(m) ? "fixKc on" : "fixKc off";
    }

    std::vector<std::string> properties(const ContactModel& m, int types) const override {
        const double k1 = m.parameter("loadingStiffness");
        return {pairProperty("eepaK1", "LoadingStiffness", types, k1),
                pairProperty("eepaK2", "UnloadingStiffness", types, m.parameter("unloadingStiffness") / k1),
                // Unused with fixKc off (n != 1): 0, so that the input says what runs.
                pairProperty("eepaKadh", "coefficientAdhesionStiffness", types,
                             eepaConstantAdhesion(m) ? m.parameter("adhesionStiffness") / k1 : 0.0),
                pairProperty("eepaF0", "pullOffForce", types, m.parameter("pullOffForce")),
                // Used only without fixKc; LIGGGHTS still asks for it.
                pairProperty("eepaGamma", "surfaceEnergy", types, 0.0),
                scalarProperty("eepaN", "overlapExponent", m.parameter("overlapExponent")),
                scalarProperty("eepaX", "adhesionExponent", m.parameter("adhesionExponent"))};
    }

    double unloadingStiffness(const ContactModel& m, const ContactPair&, double overlap) const override {
        const double n = m.parameter("overlapExponent");
        return n * m.parameter("unloadingStiffness") * std::pow(overlap, n - 1.0);
    }

    ContactTime contactTime(const ContactModel& m, const ContactPair& p) const override {
        // The unloading branch k2·δ^n is the stiffest: dF/dδ = n·k2·δ^(n−1).
        const double n = m.parameter("overlapExponent"), k2 = m.parameter("unloadingStiffness");
        const double delta = referenceOverlapFraction * p.radius;
        const double stiffness = n * k2 * std::pow(delta, n - 1.0);
        std::ostringstream branch;
        branch << "EEPA unloading branch k2 = " << k2 << " N/m^" << n;
        if (n != 1.0) branch << " (" << stiffness << " N/m at an overlap of 10 % of r = " << p.radius << " m)";
        return {std::numbers::pi * std::sqrt(p.effectiveMass / stiffness), branch.str()};
    }
};

} // namespace

bool eepaConstantAdhesion(const ContactModel& m) {
    return m.parameter("overlapExponent") == 1.0;
}

std::unique_ptr<ContactLaw> makeEepaContact() {
    return std::make_unique<EepaContact>();
}

} // namespace tabletsim::dem
