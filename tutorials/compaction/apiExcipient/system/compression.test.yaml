# The -test variant of this tutorial.
# The -test variant of this tutorial.
format: 1
die:
  source: geometry
fill:
  mass: 2.66e-4              # kg: the -test variant
  packingSeed: 1
  settledVelocity: 0.01
punch:
  velocity: 0.25
  stop: {type: solidFraction, value: 0.8}
holdTime: 1.0e-3
unloading: {velocity: 0.25}
ejection: {velocity: 0.5}
