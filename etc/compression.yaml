# Defaults for system/compression.yaml: die fill, punch motion, unloading and ejection.
format: 1
die:
  source: geometry            # geometry (system/geometry.yaml die:) | stl
fill:
  particleCount: 300          # or mass: kg (give one of the two)
  packingSeed: 12345
punch:
  velocity: 0.05              # m/s into the die
  stop:
    type: force               # force | displacement | solidFraction
    value: 1000.0             # N, m or -
holdTime: 1.0e-3              # s at the stop before unloading
unloading:
  velocity: 0.05              # m/s
ejection:
  velocity: 0.05              # m/s of the lower punch
dieWall:
  lubricated: false
  friction: 0.3               # particle–wall friction when not lubricated
timeStep: auto                # s, or auto: from the contact time of the stiffest branch
