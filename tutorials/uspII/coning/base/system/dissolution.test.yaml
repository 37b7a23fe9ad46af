format: 1
particles:
  heap:
    count: 60
    radius: 0.5e-3
    density: 1100
    spreadRadius: 4.0e-3
    settleTime: 0.05
