// Hertz–Mindlin with viscous damping from the restitution coefficient (LIGGGHTS `hertz`):
// F = 4/3·Y*·√(reff)·δ^1.5 elastically, Y* = E/(2(1−ν²)) for equal materials.
#include "ContactLaw.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tabletsim::dem {

namespace {

class HertzContact final : public ContactLaw {
public:
    std::string name() const override { return "hertz"; }
    std::string liggghtsModel() const override { return "hertz"; }
    std::vector<std::string> properties(const ContactModel&, int) const override { return {}; }

    double unloadingStiffness(const ContactModel&, const ContactPair& p, double overlap) const override {
        // Elastic: F = 4/3 Y* √(R δ) δ, so dF/dδ = 2 Y* √(R δ).
        return 2.0 * effectiveModulus(p.youngsModulus, p.poissonRatio) * std::sqrt(p.effectiveRadius * overlap);
    }

    ContactTime contactTime(const ContactModel&, const ContactPair& p) const override {
        // The shorter of the Rayleigh time and the Hertz impact duration at the fastest
        // approach, 2.87·(meff²/(reff·Y*²·v))^(1/5) (Johnson 1985, §11.4).
        const double ystar = effectiveModulus(p.youngsModulus, p.poissonRatio);
        const double rayleigh = rayleighTime(p.radius, p.density, p.youngsModulus, p.poissonRatio);
        const double v = std::max(p.impactVelocity, 1e-3);
        const double hertz =
            2.87 * std::pow(p.effectiveMass * p.effectiveMass / (p.effectiveRadius * ystar * ystar * v), 0.2);
        std::ostringstream branch;
        if (rayleigh < hertz)
            branch << "Hertz, Rayleigh time of r = " << p.radius << " m";
        else
            branch << "Hertz impact at " << v << " m/s";
        return {std::min(rayleigh, hertz), branch.str()};
    }
};

} // namespace

std::unique_ptr<ContactLaw> makeHertzContact() {
    return std::make_unique<HertzContact>();
}

} // namespace tabletsim::dem
