# 75 % API (r = 0.5 mm) and 25 % insoluble excipient (r = 0.4 mm) by mass, as the seed's
# Figs. 4.10-4.11; one parameter set for both (the seed gives one, Tables 3.1 and 4.1).
format: 1
materials:
  sodiumCarbonate:
    youngsModulus: 6.13e6
    poissonRatio: 0.225
    restitution: 0.8
    friction: 0.2
    rollingFriction: 0.02
    density: 2540.0
  excipient:
    youngsModulus: 6.13e6
    poissonRatio: 0.225
    restitution: 0.8
    friction: 0.2
    rollingFriction: 0.02
    density: 2540.0
particleTypes:
  - name: api
    role: api
    material: sodiumCarbonate
    massFraction: 0.75
    size: {type: fixed, radius: 5.0e-4}
  - name: excipient
    role: insolubleExcipient
    material: excipient
    massFraction: 0.25
    size: {type: fixed, radius: 4.0e-4}
contactModel:
  type: edinburgh
  loadingStiffness: 1.0e5
  unloadingStiffness: 4.0e6
  adhesionStiffness: 5.0e4
  overlapExponent: 1.5
  adhesionExponent: 10.0
  pullOffForce: 0.0
bonds:                        # the same bond for every pair (the seed gives one material for both)
  type: parallel
  pairs:
    - {types: [api, api], youngsModulus: contact, shearStiffnessRatio: 0.4, tensileStrength: 3.0e5, shearStrength: 3.0e5}
    - {types: [api, excipient], youngsModulus: contact, shearStiffnessRatio: 0.4, tensileStrength: 3.0e5, shearStrength: 3.0e5}
    - {types: [excipient, excipient], youngsModulus: contact, shearStiffnessRatio: 0.4, tensileStrength: 3.0e5, shearStrength: 3.0e5}
