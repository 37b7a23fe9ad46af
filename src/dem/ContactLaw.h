#pragma once
// Contact models by name (dem.yaml contactModel.type): each one class in its own file that
// says how LIGGGHTS is told about it (model keyword, settings, per-type-pair properties) and
// how long its stiffest contact lasts, which sets the DEM time step.
#include "dem/DemSettings.h"

#include <memory>
#include <string>
#include <vector>

namespace tabletsim::dem {

// The two bodies of a contact, reduced: particle–particle gives reff = r/2 and meff = m/2 for
// equal spheres; particle–wall gives reff = r, meff = m.
struct ContactPair {
    double effectiveRadius = 0; // m
    double effectiveMass = 0;   // kg
    double youngsModulus = 0;   // Pa, of the particle material
    double poissonRatio = 0;
    double density = 0;        // kg/m³
    double radius = 0;         // m, the smaller sphere
    double impactVelocity = 0; // m/s, the fastest approach expected (pour, punch, ejection)
};

struct ContactTime {
    double seconds = 0;
    std::string branch; // which branch and stiffness set it, for the log and the refusal
};

// Per-type-pair values for LIGGGHTS: element [i][j] for i, j < types (particle types first,
// then the wall types).
using PairTable = std::vector<std::vector<double>>;

class ContactLaw {
public:
    virtual ~ContactLaw() = default;
    virtual std::string name() const = 0;          // the dem.yaml name
    virtual std::string liggghtsModel() const = 0; // after `model` in pair_style gran
    // on/off settings at the end of pair_style gran and fix wall/gran
    virtual std::string liggghtsSettings(const ContactModel&) const { return {}; }
    // fix property/global commands the model needs beyond Young's modulus, Poisson ratio,
    // restitution and friction, for `types` atom types.
    virtual std::vector<std::string> properties(const ContactModel& model, int types) const = 0;
    virtual ContactTime contactTime(const ContactModel& model, const ContactPair& pair) const = 0;
    // dF/dδ (N/m) of the branch a contact at `overlap` unloads along, for a bond that takes the
    // contact's place; 0 where the model cannot say (the bond then needs its own modulus).
    virtual double unloadingStiffness(const ContactModel&, const ContactPair&, double /*overlap*/) const { return 0; }
};

// The law registered under `name`; an unknown name is an error listing the known ones.
const ContactLaw& contactLaw(const std::string& name);
std::vector<std::string> contactLawNames();

// Helpers for the laws' property commands.
std::string pairProperty(const std::string& id, const std::string& property, const PairTable& table);
std::string pairProperty(const std::string& id, const std::string& property, int types, double value);
std::string scalarProperty(const std::string& id, const std::string& property, double value);
// Hertz/Rayleigh numbers for Y* = E / (2 (1 - nu²)) of two equal materials.
double effectiveModulus(double youngsModulus, double poissonRatio);
double rayleighTime(double radius, double density, double youngsModulus, double poissonRatio);

// EEPA with LIGGGHTS' constant adhesion stiffness (fixKc on): only for an overlap exponent of 1
// (see EepaContact.cpp); otherwise fixKc off without adhesion.
bool eepaConstantAdhesion(const ContactModel& model);

std::unique_ptr<ContactLaw> makeEepaContact();
std::unique_ptr<ContactLaw> makeHertzContact();
std::unique_ptr<ContactLaw> makeHookeHysteresisContact();

} // namespace tabletsim::dem
