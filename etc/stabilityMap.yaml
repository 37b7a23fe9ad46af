# The measured stability map checkCase judges a case by: for each collision operator, the
# smallest tau - 1/2 that stayed stable at each Mach number (Ma = u_lat / c_s), without and
# with Smagorinsky LES. Made by bench/lbmStability (table and method in docs/stability.md);
# rerun it and copy its first stable column here when the kernel changes.
format: 1
source: "docs/stability.md: lbmStability -quick, 16^3 3D Taylor-Green, 5 convective times, fp32, 2026-12-14"
mach: [0.05196, 0.10392, 0.17321]  # lattice velocity 0.03, 0.06, 0.1 times sqrt(3)
minTauMinusHalf:
  bgk: [1.0e-3, 3.0e-3, 3.0e-3]
  trt: [3.0e-3, 3.0e-3, 1.0e-2]
  regularized: [1.0e-5, 1.0e-5, 1.0e-5]
withSmagorinsky:
  smagorinskyConstant: 0.1         # measured with 0.1; a smaller constant is judged without LES
  minTauMinusHalf:
    bgk: [1.0e-5, 1.0e-5, 1.0e-5]
    trt: [1.0e-5, 1.0e-5, 1.0e-5]
    regularized: [1.0e-5, 1.0e-5, 1.0e-5]
