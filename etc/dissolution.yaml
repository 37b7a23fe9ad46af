# Defaults for system/dissolution.yaml: Noyes–Whitney dissolution, water uptake, swelling.
# Sodium carbonate after the seed dissertation (Tables 2.1, 4.1); see DESIGN.md §7.
format: 1
solubility: 307.0             # kg/m³ of solution (seed: 30.7 g/100 g water at 25 °C)
diffusivity: 1.12e-9          # m²/s (25 °C value; ~1.5e-9 at 37 °C)
massTransfer:
  type: constant              # constant | sherwood
  coefficient: 1.0e-5         # m/s, K₀ of the seed
waterUptake:
  type: none                  # none | exposedArea
  rate: 1.0e-6                # m/s of water front, exposedArea only (chosen, not measured)
  maxSwellingRatio: 1.5       # final/initial radius of a disintegrant particle
bondWeakening:
  wetAdhesionFraction: 0.1    # fraction of the dry adhesion left once wetted
coupling:                     # particles in the flow (docs/validation.md, "Particles in the flow")
  resolvedDiameter: 8         # cells across from which a particle is resolved (PSM); smaller: unresolved drag.
                              # Measured: fixed-array Stokes drag -8.5 % at 6 cells, -5.1 % at 8, -2.7 % at 12;
                              # ten Cate's settling sphere within 2.5 % at 8-16 cells for Re <= 4
  drag: beetstra              # the unresolved closure: beetstra (Beetstra et al. 2007, solid fractions to 0.6)
  kernelHalfWidth: 1.5        # cells: where an unresolved particle reads the liquid and pushes it (at least 1; widened to its diameter if larger)
  demSubSteps: 2              # DEM steps per coupling step, at least 2 (the impulse then arrives within the step)
particles:                    # what dissolveTablet puts into the developed flow at release (t = 0)
  source: heap                # heap: equal spheres settled on the vessel bottom (the seed's coning study);
                              # tablet: a compaction case's ejected tablet set down on the vessel bottom
  heap:
    count: 1000
    radius: 0.5e-3            # m (seed Table 2.1)
    density: 1100             # kg/m³
    spreadRadius: 8.0e-3      # m: inserted in a cylinder of this radius on the axis, above the bowl
    seed: 1                   # packing seed: another one, another heap
    settledVelocity: 2.0e-3   # m/s: settled without flow until every particle is slower
    settleTime: 1.0           # s of DEM time at most
  tablet:                     # case: the compaction case (relative to this case), its latest compaction/<t>/
    position: [0, 0]          # m, the tablet's axis from the vessel's (x, y)
    tilt: 0                   # degrees of its axis from the vertical, about x (0: flat, as the USP drops it)
    settledVelocity: 2.0e-3   # m/s: settled on the bottom without flow once it moves slower as a body (|V| + |w|R)
    settleTime: 0.5           # s of DEM time at most (at the compaction's DEM step; pureApi -test's took 0.17 s)
contact:                      # the coupled stage's Hertz contacts (seed Table 2.1)
  youngsModulus: 6.13e6       # Pa
  poissonsRatio: 0.225
  restitution: 0.8
  friction: 0.2
  rollingFriction: 0.02
  stepsPerContact: 10         # DEM steps per contact time (the shorter of Rayleigh and Hertz impact at the tip speed)
