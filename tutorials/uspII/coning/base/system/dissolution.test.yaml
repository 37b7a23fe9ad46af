format: 1
particles:
  heap:
    count: 60
    radius: 0.5e-3
    density: 1100
    spreadRadius: 4.0e-3
    settleTime: 0.05
contact:
  youngsModulus: 6.13e5   # a tenth of the seed's: contacts 3.2x longer, 90 DEM steps a 4 mm lattice step, not 285
