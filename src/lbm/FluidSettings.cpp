#include "FluidSettings.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tabletsim::lbm {

const std::vector<std::string>& collisionModels() {
    static const std::vector<std::string> models{"bgk", "trt", "regularized"};
    return models;
}

FluidSettings readFluidSettings(const Dict& d) {
    FluidSettings s;
    const Dict medium = d.sub("medium");
    s.mediumName = medium.text("name");
    s.density = medium.number("density", Range::between(100, 5000));
    s.kinematicViscosity = medium.number("kinematicViscosity", Range::between(1e-8, 1e-2));
    s.rpm = d.number("rpm", Range::between(0, 1000));
    s.rampTime = d.number("rampTime", Range::atLeast(0));
    const Dict res = d.sub("resolution");
    const bool hasDx = res.userHas("dx"), hasCells = res.userHas("cellsAcrossVessel");
    if (hasDx && hasCells) res.fail("cellsAcrossVessel", "give either dx or cellsAcrossVessel, not both");
    if (hasCells)
        s.cellsAcrossVessel = static_cast<int>(res.integer("cellsAcrossVessel", Range::between(8, 4000)));
    else
        s.dx = res.number("dx", Range::between(1e-5, 0.02));
    s.latticeTipVelocity = d.number("latticeTipVelocity", Range{0.0, 0.3, true, false});
    const Dict collision = d.sub("collision");
    s.collision = collision.word("type", collisionModels());
    if (s.collision == "trt") s.magicParameter = collision.number("magicParameter", Range::positive());
    const Dict les = d.sub("les");
    s.les = les.word("type", {"none", "smagorinsky"}) == "smagorinsky";
    if (s.les) s.smagorinskyConstant = les.number("smagorinskyConstant", Range::between(0.01, 0.5));
    s.doublePrecision = d.word("precision", {"float", "double"}) == "double";
    const Dict psm = d.sub("psm");
    const std::vector<std::string> weightings(solidWeightingNames.begin(), solidWeightingNames.end());
    const std::string weighting = psm.word("weighting", weightings);
    s.solidWeighting = SolidWeighting(std::find(weightings.begin(), weightings.end(), weighting) - weightings.begin());
    s.coveredRelaxation = psm.number("coveredRelaxation", Range::fraction());
    return s;
}

LatticeUnits latticeUnits(const FluidSettings& s, double vesselDiameter, double tipRadius) {
    LatticeUnits u;
    u.dx = s.dx > 0 ? s.dx : vesselDiameter / s.cellsAcrossVessel;
    u.tipSpeed = 2.0 * std::numbers::pi * s.rpm / 60.0 * tipRadius;
    // With the paddle still, the tip velocity scale is undefined: use 1 cm/s for the step.
    const double speed = u.tipSpeed > 0 ? u.tipSpeed : 0.01;
    u.dt = s.latticeTipVelocity * u.dx / speed;
    u.tau = 0.5 + 3.0 * s.kinematicViscosity * u.dt / (u.dx * u.dx);
    u.mach = s.latticeTipVelocity * std::sqrt(3.0);
    u.cellReynolds = u.tipSpeed * u.dx / s.kinematicViscosity;
    u.stepsPerRevolution = s.rpm > 0 ? 60.0 / s.rpm / u.dt : 0;
    return u;
}

} // namespace tabletsim::lbm
