#pragma once
// system/dem.yaml (materials, particle types, contact model) and system/compression.yaml
// (die fill, punch motion), as compactTablet hands them to LIGGGHTS.
#include "core/Dict.h"

#include <map>
#include <string>
#include <vector>

namespace tabletsim::dem {

struct Material {
    double youngsModulus = 0, poissonRatio = 0, restitution = 0, friction = 0, rollingFriction = 0;
    double density = 0;  // kg/m³
};

// A size distribution as radius classes (m) with the mass fraction of each.
struct SizeDistribution {
    std::string type;                 // fixed | table | percentiles
    std::vector<double> radii;        // m
    std::vector<double> massFractions;  // table: per radius; fixed: {1}
    double d10 = 0, d50 = 0, d90 = 0; // m (diameters), percentiles only
};

struct ParticleType {
    std::string name, role, material;
    double massFraction = 0;
    SizeDistribution size;
};

struct ContactModel {
    std::string type;  // edinburgh | hertz | hooke/hysteresis
    std::map<std::string, double> parameters;
    std::string cohesion;  // none | sjkr | sjkr2
    double cohesionEnergyDensity = 0;
};

struct DemSettings {
    std::map<std::string, Material> materials;
    std::vector<ParticleType> types;
    ContactModel contact;
    std::vector<std::string> liggghtsCommands;  // expert pass-through, appended as given
};

const std::vector<std::string>& particleRoles();
const std::vector<std::string>& contactModels();
DemSettings readDemSettings(const Dict& dem);

struct CompressionSettings {
    std::string dieSource;  // geometry | stl
    long long particleCount = 0;
    double fillMass = 0;    // kg; 0 when given as a count
    long long packingSeed = 0;
    double punchVelocity = 0;
    std::string stopType;   // force | displacement | solidFraction
    double stopValue = 0;
    double holdTime = 0, unloadingVelocity = 0, ejectionVelocity = 0;
    bool lubricated = false;
    double wallFriction = 0;
    double timeStep = 0;    // s; 0 = auto
};

CompressionSettings readCompressionSettings(const Dict& compression);

} // namespace tabletsim::dem
