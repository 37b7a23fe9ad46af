# Defaults for system/control.yaml: run control for every stage, as OpenFOAM's controlDict.
format: 1
startFrom: latestTime    # latestTime | startTime | firstTime
startTime: 0             # s; used with startFrom: startTime
maxClockTime: 0          # s of wall time; > 0: write a complete time folder and stop cleanly
progressInterval: 10     # s of wall time between progress lines
writeFormat: binary      # binary | ascii (VTK files)
spinUp:
  endTime: 30            # s of paddle time at most; stops earlier once the flow is developed
  writeInterval: 5       # s
  developedFlow:         # stop once the revolution means of the mean kinetic energy and of the
    tolerance: 0.01      # paddle torque each drift by less than this (relative) over the window,
    window: 5            # revolutions, on a least-squares line, or by less than the line's own
                         # 95 % confidence (the trend lost in the scatter)
    samplesPerRevolution: 36   # kinetic energy samples (and torque.csv rows); the torque is summed once per degree
    minimumRevolutions: 3
dissolution:             # dissolveTablet, on the release clock (t = 0 when the particles go in)
  endTime: 1800          # s
  writeInterval: 60      # s
  sampleInterval: 0.1    # s between rows of postProcessing/particles
functions: {}            # named function objects: probes, samplingZone, profiles, torque
