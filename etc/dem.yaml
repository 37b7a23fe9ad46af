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
  type: edinburgh             # edinburgh | hertz | hooke/hysteresis
  loadingStiffness: 1.0e5     # N/m^overlapExponent, k1 (seed Table 3.1)
  unloadingStiffness: 4.0e6   # k2
  adhesionStiffness: 5.0e4    # k_adh
  overlapExponent: 1.5
  adhesionExponent: 10.0
  pullOffForce: 0.0           # N, f0
cohesion:
  type: none                  # none | sjkr | sjkr2
  energyDensity: 0.0          # J/m³, sjkr only
liggghts: []                  # expert pass-through: raw LIGGGHTS commands, appended as given
