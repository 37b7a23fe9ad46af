# Default lattice throughput for checkCase's run-time estimates, used when this machine has no
# measurement of its own ($HOME/.tabletsim/throughput.yaml, written by a full run of
# build/bin/lbmThroughput). Measured on the project's 2-core AMD EPYC VM, 2 threads, MLUPS over
# all cells of the box (docs/performance.md has the runs and the commands).
format: 1
cpu: AMD EPYC (2-core VM, the project's CI machine)
threads: 2
measured: "2026-12-15, docs/performance.md"
# tutorials/quickstart's spin-up: 1 mm, 112 x 112 x 134 cells, 4681 steps in 45.8 s of wall
# time (set-up and two time folders included); the full lbmThroughput vessel line gave 247.
vessel: 172.0
# The coupled stage's DEM, seconds per particle per DEM step, one thread: the coning study's
# 100 rpm heap of 1000 spheres moving in the developed 1 mm flow (docs/performance.md, "Particles
# in the flow": 0.37 ms a DEM step; at rest 0.12 ms).
demParticleStep: 3.7e-7
# The same for a compacted tablet resting on the vessel bottom (the compaction's EEPA contacts and
# its parallel bonds): the 1203 particles of tutorials/compaction/pureApi in the 1 mm flow at
# 50 rpm, 321 750 DEM steps in 949 s, 2.45e-6 (the 200 of its -test tablet: 1.47e-6; both with
# the other core busy; docs/validation.md, "The compacted tablet in the vessel").
demTabletParticleStep: 2.45e-6
# lbmThroughput full run (304^3 box), 2 cores, 2026-12-15 05:12.
box:
  bgk fp32: 331.6
  trt fp32: 325.4
  regularized fp32: 356.3
  trt+les fp32: 286.6
  bgk fp64: 208.9
  trt fp64: 200.9
  regularized fp64: 195.0
  trt+les fp64: 166.5
