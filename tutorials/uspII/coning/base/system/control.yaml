format: 1
startFrom: latestTime
maxClockTime: 0          # s of wall time per sitting; > 0: stop cleanly, Allrun continues from there
spinUp:
  endTime: 120           # s; the base flow stops once developed, each speed's clone once developed again
  writeInterval: 10
dissolution:             # on the release clock: t = 0 when the heap is released into the flow
  endTime: 20
  writeInterval: 2
  sampleInterval: 0.1
