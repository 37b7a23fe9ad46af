# The seed's coning study (§2.5.2, Table 2.1): about a thousand spheres of r = 0.5 mm and
# 1100 kg/m³, settled on the vessel bottom under the paddle, then released into the flow.
format: 1
particles:
  source: heap
  heap:
    count: 1000
    radius: 0.5e-3
    density: 1100
    spreadRadius: 8.0e-3
    seed: 1
contact:                 # the seed's Table 2.1
  youngsModulus: 6.13e6
  poissonsRatio: 0.225
  restitution: 0.8
  friction: 0.2
  rollingFriction: 0.02
