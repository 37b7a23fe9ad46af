#pragma once
// system/dissolution.yaml: Noyes–Whitney dissolution of the API, water uptake and swelling of
// disintegrants, and how wetting weakens the bonds of the compact.
#include "core/Dict.h"

#include <string>

namespace tabletsim::dissolution {

struct DissolutionSettings {
    double solubility = 0;              // kg/m³, C_s
    double diffusivity = 0;             // m²/s, D
    std::string massTransfer;           // constant | sherwood
    double massTransferCoefficient = 0; // m/s, K (constant)
    std::string waterUptake;            // none | exposedArea
    double uptakeRate = 0;              // m/s
    double maxSwellingRatio = 1;
    double wetAdhesionFraction = 1;
};

DissolutionSettings readDissolutionSettings(const Dict& dissolution);

} // namespace tabletsim::dissolution
