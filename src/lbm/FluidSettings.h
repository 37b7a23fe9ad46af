#pragma once
// system/fluid.yaml: the medium, the paddle speed and how the lattice Boltzmann flow is run.
#include "SolidWeighting.h"
#include "core/Dict.h"

#include <string>

namespace tabletsim::lbm {

struct FluidSettings {
    std::string mediumName;
    double density = 0;            // kg/m³
    double kinematicViscosity = 0; // m²/s
    double rpm = 0;
    double rampTime = 0; // s
    double dx = 0;       // m; 0 when given as cells across the vessel
    int cellsAcrossVessel = 0;
    double latticeTipVelocity = 0;
    std::string collision;     // bgk | trt | regularized
    double magicParameter = 0; // TRT Λ
    bool les = false;
    double smagorinskyConstant = 0;
    bool doublePrecision = false;
    // psm: how the solid term acts (StreamCollide.h).
    SolidWeighting solidWeighting = SolidWeighting::nobleTorczynski;
    double coveredRelaxation = 0.5;
};

const std::vector<std::string>& collisionModels();
FluidSettings readFluidSettings(const Dict& fluid);

// Lattice numbers derived from the settings and the paddle tip radius (DESIGN.md §4 units).
struct LatticeUnits {
    double dx = 0, dt = 0;   // m, s
    double tipSpeed = 0;     // m/s
    double tau = 0;          // relaxation time of the shear viscosity
    double mach = 0;         // u_lat / c_s
    double cellReynolds = 0; // U_tip dx / ν
    double stepsPerRevolution = 0;
};
LatticeUnits latticeUnits(const FluidSettings& s, double vesselDiameter, double tipRadius);

} // namespace tabletsim::lbm
