// Walton–Braun hysteresis (LIGGGHTS `hooke/hysteresis`): loading kn from Hooke's
// characteristic-velocity rule, unloading up to kn·unloadingStiffnessRatio, adhesion kn·kc.
#include "ContactLaw.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace tabletsim::dem {

namespace {

class HookeHysteresisContact final : public ContactLaw {
public:
    std::string name() const override { return "hooke/hysteresis"; }
    std::string liggghtsModel() const override { return "hooke/hysteresis"; }

    std::vector<std::string> properties(const ContactModel& m, int types) const override {
        return {scalarProperty("hyVchar", "characteristicVelocity", m.parameter("characteristicVelocity")),
                pairProperty("hyK2", "coefficientMaxElasticStiffness", types, m.parameter("unloadingStiffnessRatio")),
                pairProperty("hyKc", "coefficientAdhesionStiffness", types, m.parameter("adhesionStiffnessRatio")),
                pairProperty("hyPhi", "coefficientPlasticityDepth", types, m.parameter("plasticityDepth"))};
    }

    ContactTime contactTime(const ContactModel& m, const ContactPair& p) const override {
        // LIGGGHTS' hooke: kn = 16/15·√reff·Y*·(15·meff·v²/(16·√reff·Y*))^(1/5).
        const double ystar = effectiveModulus(p.youngsModulus, p.poissonRatio);
        const double v = m.parameter("characteristicVelocity"), sr = std::sqrt(p.effectiveRadius);
        const double kn =
            16.0 / 15.0 * sr * ystar * std::pow(15.0 * p.effectiveMass * v * v / (16.0 * sr * ystar), 0.2);
        const double k2 = kn * m.parameter("unloadingStiffnessRatio");
        std::ostringstream branch;
        branch << "hooke/hysteresis unloading k2 = " << k2 << " N/m";
        return {std::numbers::pi * std::sqrt(p.effectiveMass / k2), branch.str()};
    }
};

} // namespace

std::unique_ptr<ContactLaw> makeHookeHysteresisContact() {
    return std::make_unique<HookeHysteresisContact>();
}

} // namespace tabletsim::dem
