# Published numbers for the Shah et al. 1998 profiles beside this file.
#
# f2 (point estimates): bootf2 0.4.1, tests/testthat/test_calcf2.R, "test data from Shah et al 1998":
# calcf2(shah1998$testN, shah1998$ref, regulation = "FDA", both.TR.85 = TRUE) rounded to 2 decimals.
# That is our fda rule set (points up to the first where both means are >= 85 %: all four here).
f2:
  - {test: test1.csv, rules: fda, f2: 60.03}
  - {test: test2.csv, rules: fda, f2: 51.08}
  - {test: test3.csv, rules: fda, f2: 51.19}
  - {test: test4.csv, rules: fda, f2: 50.07}
  - {test: test5.csv, rules: fda, f2: 48.05}
# Bootstrap: published at `publishedResamples`, ours at `resamples` with another generator, so each
# bound must agree within `tolerance`: about three times the Monte-Carlo standard error of the
# published bound (sd_boot * sqrt(p (1 - p) / B) / phi(z_p) at p = 0.05) plus ours.
bootstrap:
  # bootf2 0.4.1 tests/testthat/test_bootf2.R: bootf2(test1, ref, n.boots = 1000, min.points = 3),
  # regulation EMA (default; points 30, 60, 90 min), expected f2 of Ma et al. 2000 (exp.f2):
  # f2o 56.83, boot.mean 57.40, "Percentile (boot)" 50.03-67.04, "BCa (boot)" 49.82-66.695.
  # bootf2 applies the 85 % rule to each resample's means (reselectPoints): resamples whose test
  # mean at 90 min falls below 85 % use 180 min too. Bootstrap sd about (64.79 - 47.74) / 3.29 = 5.2 from its normal interval: MC error of a 5 %
  # bound at B = 1000 about 0.35, of the mean 0.16.
  - {test: test1.csv, rules: ema, estimator: expected, reselectPoints: true, publishedResamples: 1000, resamples: 20000,
     f2: 56.83, f2Tolerance: 0.005, mean: 57.40, meanTolerance: 0.6,
     percentile: [50.03, 67.04], tolerance: 1.3}
  # Its "BCa (boot)" 49.82-66.695 is not compared: boot::boot.ci estimates the acceleration from
  # regression influence values (empinf), ours from the jackknife as Shah et al. 1998 and disprofas
  # do; ours gives 49.35-65.24 at 20000 resamples. The disprofas case below checks BCa.
  # disprofas documentation, man/examples/examples_summary.bootstrap_f2.R: bootstrap_f2(dip2 batches
  # b0 and b4, tcol = 5:8, rand_mode = "complete", rr = 200, new_seed = 421, use_ema = "no"):
  # original 50.07187, 90 % Percentile (48.43, 51.68), BCa (48.69, 51.99). dip2 b0/b4 are Shah's
  # reference and batch 4 (the same f2, 50.07187, on all four points). Bootstrap sd 0.95: MC error
  # of a 5 % bound at B = 200 about 0.14.
  - {test: test4.csv, rules: fda, estimator: estimated, publishedResamples: 200, resamples: 20000,
     f2: 50.07187, f2Tolerance: 0.00001, percentile: [48.43, 51.68], bca: [48.69, 51.99], tolerance: 0.5}
