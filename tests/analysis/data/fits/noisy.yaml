# Noisy synthetic profiles beside this file, fitted by gnuplot 5.4 patchlevel 4 (Debian gnuplot-nox)
# as the independent fitter, with the command (run in this folder):
#   gnuplot gnuplot-fit.gp
# which prints the lines copied below (FIT_LIMIT 1e-15; errors are gnuplot's asymptotic standard
# errors, rescaled by sqrt(WSSR/ndf) as ours are).
# Parameters agree within 1e-4 relative, except the Weibull lag time: gnuplot stops at Tlag = 2.93771
# with WSSR 14.0775740, ours goes on to 2.93702 with 14.0775728 (lower), 2.4e-4 apart. The standard
# errors agree within 2e-3 relative (1.1e-3 and 1.4e-3 measured at worst): gnuplot's derivatives are one-sided differences with a relative
# step of 1e-3 (its fit.c DELTA), ours central differences.
tolerance: 1.0e-4
errorTolerance: 2.0e-3
fits:
  - {file: firstOrder.csv, model: first-order, values: [0.0596361994929], errors: [0.000779923425567]}
  - {file: weibull.csv, model: weibull, tolerance: 3.0e-4, values: [25.0590136362, 1.41410807234, 2.937708364],
     errors: [1.27038883371, 0.0992580532102, 1.0598229345]}
  - {file: korsmeyerPeppas.csv, model: korsmeyer-peppas, values: [7.37684048389, 0.629861518163],
     errors: [0.561616637881, 0.0273702046192]}
