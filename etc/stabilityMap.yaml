# The measured stability map checkCase and spinUpFlow judge a case by: for each collision
# operator, the smallest tau - 1/2 that stayed stable at each Mach number (Ma = u_lat / c_s),
# without and with Smagorinsky LES. Made by bench/lbmStability (tables, commands and method in
# docs/stability.md); rerun it and copy its first stable column here when the kernel changes.
# A row's limit is the smallest tau - 1/2 of the walk 1e-1, 3e-2, 1e-2, ... 1e-5 that survived;
# nothing below what was run is accepted.
format: 1
source: "docs/stability.md: lbmStability -size 32 -convective 20, 3D Taylor-Green, fp32, 2026-12-18"
mach: [0.05196, 0.10392, 0.17321]  # lattice velocity 0.03, 0.06, 0.1 times sqrt(3)
minTauMinusHalf:
  # 32^3 Taylor-Green, 20 convective times (lbmStability -size 32 -convective 20, the kernel
  # as of fbc7a99, 2026-12-18): the first stable tau - 1/2 above the first failure. The 16^3 /
  # 5 convective times map of 2026-12-14 gave the same or smaller limits (regularized 1e-5):
  # the finer grid is the harder one (its failures come within 1-2 convective times).
  bgk: [1.0e-3, 3.0e-3, 1.0e-2]
  trt: [3.0e-3, 1.0e-2, 1.0e-2]
  regularized: [3.0e-4, 3.0e-4, 1.0e-3]
withSmagorinsky:
  # In the developed 1 mm vessel flow (tau - 1/2 = 1.07e-3, Ma 0.173) trt + Smagorinsky 0.10
  # diverged 2.3 revolutions after taking over from a developed trt + 0.14 flow, while 0.14 ran
  # 30 revolutions (docs/stability.md, 2026-12-15): a constant below 0.14 is judged without LES.
  smagorinskyConstant: 0.14
  source: "docs/stability.md: Smagorinsky 0.14, 32^3 Taylor-Green over 20 convective times and the 2 mm vessel over 10 revolutions from rest (lbmStability), fp32, 2026-12-18"
  # Each limit is the larger of two runs at 0.14, fp32, 2026-12-18: the 32^3 Taylor-Green over
  # 20 convective times (lbmStability -size 32 -convective 20 -les: every operator and Ma stable
  # down to 1e-5) and the USP vessel at 2 mm, 50 rpm from rest, for 10 revolutions
  # (lbmStability -vessel -dx 0.002 -revolutions 10 -les -tau 1e-5 -latticeVelocity
  # 0.03,0.06,0.1: stable at every operator and Ma). Nothing below 1e-5 was run. The vessel's
  # developed flows at 0.14 reach 5.4e-4 (2 mm, 40 revolutions, Ma 0.173), 2.7e-4 (2 mm,
  # 40 revolutions, Ma 0.087), 1.07e-3 (1 mm, 30 revolutions) and 2.1e-3 (0.5 mm, revolutions
  # 40-52); the 1 mm lattice was not run below 1.07e-3 at Ma 0.173 (docs/validation.md).
  minTauMinusHalf:
    bgk: [1.0e-5, 1.0e-5, 1.0e-5]
    trt: [1.0e-5, 1.0e-5, 1.0e-5]
    regularized: [1.0e-5, 1.0e-5, 1.0e-5]
