# Defaults for system/dem.yaml: materials, particle types and the contact model (LIGGGHTS).
# Sodium carbonate after the seed dissertation (Tables 3.1, 4.1); see DESIGN.md §5, §7.
format: 1
materials:
  sodiumCarbonate:
    youngsModulus: 6.13e6     # Pa
    poissonRatio: 0.225
    restitution: 0.8
    friction: 0.2
    rollingFriction: 0.02
    density: 2540.0           # kg/m³
particleTypes:
  - name: api
    role: api                 # api | solubleExcipient | insolubleExcipient | disintegrant
    material: sodiumCarbonate
    massFraction: 1.0
    size:
      type: fixed             # fixed | table | percentiles
      radius: 5.0e-4          # m (or diameter:)
contactModel:
  type: edinburgh             # edinburgh (EEPA) | hertz | hooke/hysteresis
  # edinburgh: absolute stiffnesses as in the seed (Tables 3.1, 4.1), handed to LIGGGHTS'
  # edinburgh/stiffness (docs/compaction.md gives the mapping). Its constant adhesion stiffness
  # (fixKc on) is right for overlapExponent 1 only; with another exponent the adhesion branch
  # must be negligible (as the seed's exponent 10 makes it) and LIGGGHTS runs without it.
  loadingStiffness: 1.0e5     # k1, N/m^overlapExponent
  unloadingStiffness: 4.0e6   # k2 (the stiffest branch: it sets the time step)
  adhesionStiffness: 5.0e4    # k_adh, N/m^adhesionExponent (-k_adh·δ^x: 5e-39 N at δ = 50 µm)
  overlapExponent: 1.5        # n for k1 and k2
  adhesionExponent: 10.0      # n for k_adh
  pullOffForce: 0.0           # N, f0
  # hooke/hysteresis (Walton-Braun) only: ratios to the loading stiffness
  unloadingStiffnessRatio: 5.0   # k2max/k1
  adhesionStiffnessRatio: 0.0    # kc/k1
  plasticityDepth: 0.1           # phiF, fraction of the particle diameter
  characteristicVelocity: 0.5    # m/s, for the loading stiffness of hooke
bonds:
  # Cohesion formed by compaction: a parallel bond (Potyondy & Cundall 2004) at every particle
  # contact of the compact at the end of the hold, computed by tabletsim and applied through
  # LIGGGHTS' fix external each DEM step (docs/compaction.md). Stresses are on the soft
  # particles' scale (Y* = 4.7 MPa here, about 1/1000 of a real tablet's): see docs/compaction.md.
  type: parallel              # parallel | none (the compact holds by friction only)
  radiusMultiplier: 1.0       # bond radius / radius of the contact circle (the overlap at formation)
  dampingRatio: 0.5           # of the bond's normal, shear, bending and twisting springs (1 = critical)
  momentContribution: 0.0     # share of bending and twist in the stresses that break a bond (Potyondy
                              # 2015's factor; 1 breaks most bonds by bending as the compact unloads)
  restTime: 5.0e-3            # s the ejected tablet rests, its bonds creeping to the state they are in:
                              # the residual stress a tablet sheds before it is tested (docs/compaction.md)
  pairs:                      # type pairs that bond; a pair not listed does not
    - types: [api, api]
      youngsModulus: contact  # the contact's unloading stiffness where it formed, or Pa: E/(r_i + r_j) per area
      shearStiffnessRatio: 0.4  # shear/normal stiffness per area (G/E = 1/(2(1 + nu)))
      tensileStrength: 3.0e5  # Pa, dry
      shearStrength: 3.0e5    # Pa, dry
  wetting:                    # bond strength falls linearly with the mean wetness w of its two particles
    wetStrengthFraction: 0.14 # wet / dry strength (van der Waals across water, DESIGN.md §4)
    fullyWetAt: 1.0           # w at which the strength reaches that fraction
cohesion:
  type: none                  # none | sjkr | sjkr2
  energyDensity: 0.0          # J/m³, sjkr only
liggghts: []                  # expert pass-through: raw LIGGGHTS commands, one per entry, run after
                              # the set-up and before the pour (e.g. "neigh_modify every 1")
