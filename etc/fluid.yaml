# Defaults for system/fluid.yaml: medium, paddle speed and the lattice Boltzmann flow.
format: 1
medium:
  name: water37C
  density: 993.3              # kg/m³, water at 37 °C
  kinematicViscosity: 6.97e-7 # m²/s, water at 37 °C
rpm: 50
rampTime: 0                   # s from rest to rpm; 0 starts at full speed
resolution:
  dx: 1.0e-3                  # m; or cellsAcrossVessel: N (give one of the two)
latticeTipVelocity: 0.1       # paddle tip speed in lattice units (Ma = u/c_s = 0.17)
collision:
  type: trt                   # bgk | trt | regularized
  magicParameter: 0.1875      # TRT only: Λ
les:
  type: smagorinsky           # none | smagorinsky
  smagorinskyConstant: 0.14
precision: float              # float | double
psm:                          # the solid term of walls and paddle (partially saturated cells)
  weighting: nobleTorczynski  # nobleTorczynski (with tau0) | localTau (with the LES tau) | volumeFraction (B = eps)
  coveredRelaxation: 0.5      # share of the bounced non-equilibrium part a wholly covered moving cell relaxes, 0..1
