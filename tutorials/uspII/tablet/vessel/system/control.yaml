format: 1
startFrom: latestTime
maxClockTime: 0          # s of wall time per sitting; > 0: stop cleanly, Allrun continues from there
spinUp:
  endTime: 120           # s: stops once developed
  writeInterval: 10
dissolution:             # on the release clock: t = 0 when the settled tablet meets the flow
  endTime: 1
  writeInterval: 0.1
  sampleInterval: 0.01
