format: 1
startFrom: latestTime
spinUp:
  endTime: 2
  writeInterval: 0.5
functions:
  samplingPoints:
    type: probes
    points:
      uspSamplingZone: [0.0, 0.035, 0.0875]
    fields: [U, p]
