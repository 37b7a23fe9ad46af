#pragma once
// system/dissolution.yaml: Noyes–Whitney dissolution of the API, water uptake and swelling of
// disintegrants, and how wetting weakens the bonds of the compact.
#include "core/Dict.h"

#include <array>
#include <filesystem>
#include <string>

namespace tabletsim::dissolution {

// particles: what dissolveTablet puts into the developed flow at release (t = 0). heap: equal
// spheres inserted in a cylinder on the axis above the bowl, settled without flow (the seed's
// coning study, §2.5.2).
struct HeapSource {
    long long count = 0;
    double radius = 0, density = 0; // m, kg/m³
    double spreadRadius = 0;        // m, of the insertion cylinder
    long long seed = 0;
    double settledVelocity = 0;     // m/s: settled when every particle is slower
    double settleTime = 0;          // s of DEM time at most
};

// particles.tablet: the ejected tablet of a compaction case (its latest compaction/<t>/, with
// its bonds) set down flat on the vessel bottom, `position` off the axis, tilted about x, and
// settled there without flow (the bowl leaves a gap under a flat tablet's rim).
struct TabletSource {
    std::filesystem::path compactionCase; // as written: relative to the case
    std::array<double, 2> position{0, 0}; // m, of its axis from the vessel's
    double tilt = 0;                      // degrees, of its axis from the vertical
    double settledVelocity = 0;           // m/s
    double settleTime = 0;                // s of DEM time at most
};

// contact: the coupled stage's Hertz contacts between particles and with vessel and paddle
// (the compaction's EEPA step would cost 20-40x the flow; docs/validation.md).
struct CoupledContact {
    double youngsModulus = 0, poissonRatio = 0, restitution = 0, friction = 0, rollingFriction = 0;
    double stepsPerContact = 0; // DEM steps per Hertz contact time, at least
};

struct DissolutionSettings {
    double solubility = 0;              // kg/m³, C_s
    double diffusivity = 0;             // m²/s, D
    std::string massTransfer;           // constant | sherwood
    double massTransferCoefficient = 0; // m/s, K (constant)
    std::string waterUptake;            // none | exposedArea
    double uptakeRate = 0;              // m/s
    double maxSwellingRatio = 1;
    double wetAdhesionFraction = 1;
    // coupling: how particles meet the flow (coupling/*): resolved (PSM) from this many cells
    // across, else unresolved with this drag closure and kernel; DEM steps per coupling step.
    double resolvedDiameter = 8;
    std::string drag;
    double kernelHalfWidth = 1.5;
    long long demSubSteps = 2;
    std::string source; // heap | tablet
    HeapSource heap;
    TabletSource tablet;
    CoupledContact contact;
};

// The coupling mode of a particle `diameter` (m) across on cells of dx (m).
bool resolved(const DissolutionSettings& s, double diameter, double dx);

DissolutionSettings readDissolutionSettings(const Dict& dissolution);

} // namespace tabletsim::dissolution
