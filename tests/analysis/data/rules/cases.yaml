# Each rule of each rule set, violated (or applied) by a pair of the synthetic profiles beside this
# file, and the rule name the comparison must report. timesUsed: the points f2 may use afterwards.
# status: violated (f2 is not valid evidence), applied (points dropped / a note), refused (an error).
cases:
  - {rules: fda, reference: refZero.csv, test: testZero.csv, rule: timeZero, status: applied, timesUsed: [5, 10, 15, 20, 30, 45]}
  - {rules: fda, reference: ref.csv, test: testOtherGrid.csv, rule: sameTimes, status: refused}
  - {rules: fda, reference: ref.csv, test: testOtherGrid.csv, commonPoints: true, rule: sameTimes, status: applied, timesUsed: [5, 10, 15, 30, 45]}
  - {rules: fda, reference: refFast.csv, test: testFast.csv, rule: minTimePoints, status: violated, timesUsed: [10, 20]}
  - {rules: fda, reference: refSix.csv, test: testSix.csv, rule: minUnits, status: violated}
  - {rules: fda, reference: ref.csv, test: testCvEarly.csv, rule: cvEarly, status: violated}
  - {rules: fda, reference: ref.csv, test: testCvLater.csv, rule: cvLater, status: violated}
  - {rules: fda, reference: refRapid.csv, test: testRapid.csv, rule: rapidDissolution, status: applied}
  - {rules: ema, reference: refZero.csv, test: testZero.csv, rule: timeZero, status: applied, timesUsed: [5, 10, 15, 20, 30, 45]}
  - {rules: ema, reference: ref.csv, test: testOtherGrid.csv, rule: sameTimes, status: refused}
  - {rules: ema, reference: ref.csv, test: testOtherGrid.csv, commonPoints: true, rule: sameTimes, status: applied, timesUsed: [5, 10, 15, 30, 45]}
  - {rules: ema, reference: refFast.csv, test: testFast.csv, rule: minTimePoints, status: violated, timesUsed: [10, 20]}
  - {rules: ema, reference: refSix.csv, test: testSix.csv, rule: minUnits, status: violated}
  - {rules: ema, reference: ref.csv, test: testCvEarly.csv, rule: cvEarly, status: violated}
  - {rules: ema, reference: ref.csv, test: testCvLater.csv, rule: cvLater, status: violated}
  - {rules: ema, reference: refRapid.csv, test: testRapid.csv, rule: rapidDissolution, status: applied}
  - {rules: who, reference: refZero.csv, test: testZero.csv, rule: timeZero, status: applied, timesUsed: [5, 10, 15, 20, 30, 45]}
  - {rules: who, reference: ref.csv, test: testOtherGrid.csv, rule: sameTimes, status: refused}
  - {rules: who, reference: ref.csv, test: testOtherGrid.csv, commonPoints: true, rule: sameTimes, status: applied, timesUsed: [5, 10, 15, 30, 45]}
  - {rules: who, reference: refFast.csv, test: testFast.csv, rule: minTimePoints, status: violated, timesUsed: [10, 20]}
  - {rules: who, reference: refSix.csv, test: testSix.csv, rule: minUnits, status: violated}
  - {rules: who, reference: ref.csv, test: testCvEarly.csv, rule: cvEarly, status: violated}
  - {rules: who, reference: ref.csv, test: testCvLater.csv, rule: cvLater, status: violated}
  - {rules: who, reference: refRapid.csv, test: testRapid.csv, rule: rapidDissolution, status: applied}
  # The 85 % cut-off differs: FDA after both >= 85 % (30 min), EMA after either (20 min, the test),
  # WHO after the reference (30 min).
  - {rules: fda, reference: refCut.csv, test: testCut.csv, rule: cutoff85, status: applied, timesUsed: [10, 20, 30]}
  - {rules: ema, reference: refCut.csv, test: testCut.csv, rule: cutoff85, status: applied, timesUsed: [10, 20]}
  - {rules: who, reference: refCut.csv, test: testCut.csv, rule: cutoff85, status: applied, timesUsed: [10, 20, 30]}
  # A clean pair reports no violation and the expected f2 (by hand: 50 log10(100/sqrt(17)) = 69.24).
  - {rules: fda, reference: ref.csv, test: test.csv, rule: none, status: none, f2: 69.2388, timesUsed: [5, 10, 15, 20, 30, 45]}
  # The test slower than the reference: FDA waits for both (45 min), EMA and WHO cut at the reference's 30 min.
  - {rules: fda, reference: refCut.csv, test: testSlowCut.csv, rule: cutoff85, status: applied, timesUsed: [10, 20, 30, 45]}
  - {rules: ema, reference: refCut.csv, test: testSlowCut.csv, rule: cutoff85, status: applied, timesUsed: [10, 20, 30]}
  - {rules: who, reference: refCut.csv, test: testSlowCut.csv, rule: cutoff85, status: applied, timesUsed: [10, 20, 30]}
