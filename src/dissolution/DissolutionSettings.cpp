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
    const Dict c = d.sub("coupling");
    // Below 4 cells a PSM sphere is a lattice artefact (array drag off by more than 10 %); above
    // 64 the coupled run would be a resolution study, not a dissolution test.
    s.resolvedDiameter = c.number("resolvedDiameter", Range::between(4, 64));
    s.drag = c.word("drag", {"beetstra"});
    s.kernelHalfWidth = c.number("kernelHalfWidth", Range::between(1, 8));
    // One DEM step a coupling step leaves half of each new force to the next step (FluidLoads).
    s.demSubSteps = c.integer("demSubSteps", Range::between(2, 100000));
    const Dict particles = d.sub("particles");
    s.source = particles.word("source", {"heap", "tablet"});
    particles.accept(s.source == "heap" ? "tablet" : "heap"); // the other source's settings may stay
    if (s.source == "heap") {
        const Dict heap = particles.sub("heap");
        s.heap.count = heap.integer("count", Range::between(1, 1e6));
        s.heap.radius = heap.number("radius", Range::between(1e-6, 5e-3));
        s.heap.density = heap.number("density", Range::positive());
        s.heap.spreadRadius = heap.number("spreadRadius", Range::positive());
        if (s.heap.spreadRadius < 2 * s.heap.radius)
            heap.fail("spreadRadius", "the insertion cylinder must be at least one particle diameter (" +
                                          std::to_string(2 * s.heap.radius) + " m) wide");
        s.heap.seed = heap.integer("seed", Range::between(1, 100000)); // distinct seeds: distinct heaps
        s.heap.settledVelocity = heap.number("settledVelocity", Range::positive());
        s.heap.settleTime = heap.number("settleTime", Range::positive());
    } else {
        const Dict tablet = particles.sub("tablet");
        if (!tablet.has("case"))
            tablet.fail("case", "no compaction case given: the directory (relative to this case) whose latest "
                                "compaction/<t>/ holds the ejected tablet, e.g. case: ../pureApi");
        s.tablet.compactionCase = tablet.text("case");
        const std::vector<double> at = tablet.vector("position", 2);
        s.tablet.position = {at[0], at[1]};
        s.tablet.tilt = tablet.number("tilt", Range::between(0, 90));
        s.tablet.settledVelocity = tablet.number("settledVelocity", Range::positive());
        s.tablet.settleTime = tablet.number("settleTime", Range::positive());
    }
    const Dict contact = d.sub("contact");
    s.contact.youngsModulus = contact.number("youngsModulus", Range::positive());
    s.contact.poissonRatio = contact.number("poissonsRatio", Range::between(0, 0.5));
    s.contact.restitution = contact.number("restitution", Range::between(0.05, 1));
    s.contact.friction = contact.number("friction", Range::atLeast(0));
    s.contact.rollingFriction = contact.number("rollingFriction", Range::atLeast(0));
    // Fewer than 10 steps a contact loses energy to the integrator (dem::minStepsPerContact).
    s.contact.stepsPerContact = contact.number("stepsPerContact", Range::between(10, 1000));
    return s;
}

bool resolved(const DissolutionSettings& s, double diameter, double dx) { return diameter / dx >= s.resolvedDiameter; }

} // namespace tabletsim::dissolution
