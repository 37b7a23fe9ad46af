#include "DissolutionSettings.h"

namespace tabletsim::dissolution {

DissolutionSettings readDissolutionSettings(const Dict& d) {
    DissolutionSettings s;
    s.solubility = d.number("solubility", Range::positive());
    s.diffusivity = d.number("diffusivity", Range::between(1e-13, 1e-6));
    const Dict mt = d.sub("massTransfer");
    s.massTransfer = mt.word("type", {"constant", "sherwood"});
    if (s.massTransfer == "constant") s.massTransferCoefficient = mt.number("coefficient", Range::positive());
    const Dict wu = d.sub("waterUptake");
    s.waterUptake = wu.word("type", {"none", "exposedArea"});
    if (s.waterUptake != "none") {
        s.uptakeRate = wu.number("rate", Range::positive());
        s.maxSwellingRatio = wu.number("maxSwellingRatio", Range::between(1.0, 10.0));
    }
    s.wetAdhesionFraction = d.sub("bondWeakening").number("wetAdhesionFraction", Range::fraction());
    return s;
}

} // namespace tabletsim::dissolution
