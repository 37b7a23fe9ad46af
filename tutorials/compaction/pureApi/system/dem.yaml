# Pure API (sodium carbonate), r = 0.5 mm, EEPA with the seed's values (Tables 3.1, 4.1).
format: 1
materials:
  sodiumCarbonate:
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
    massFraction: 1.0
    size: {type: fixed, radius: 5.0e-4}
contactModel:
  type: edinburgh
  loadingStiffness: 1.0e5
  unloadingStiffness: 4.0e6
  adhesionStiffness: 5.0e4
  overlapExponent: 1.5
  adhesionExponent: 10.0
  pullOffForce: 0.0
