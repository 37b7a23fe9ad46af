# -test: a 4 mm flow counted developed after 5 revolutions (a loose tolerance), 0.1 s of release.
format: 1
startFrom: latestTime
spinUp:
  endTime: 20
  writeInterval: 10
  developedFlow: {tolerance: 0.5, window: 5, minimumRevolutions: 3}
dissolution:
  endTime: 0.1
  writeInterval: 0.05
  sampleInterval: 0.01
