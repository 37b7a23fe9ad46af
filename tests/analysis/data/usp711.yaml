# USP <711> Dissolution, Acceptance Table 1 (immediate release) and Table 2 (extended release).
# Synthetic unit values chosen to pass or fail one stage each; the verdicts follow from the tables:
# S1: 6 units each >= Q+5. S2: 12 units, mean >= Q, none < Q-15. S3: 24, mean >= Q, <= 2 < Q-15, none < Q-25.
# L1: 6 units within every range. L2: 12, means within, none more than 10 % outside.
# L3: 24, means within, <= 2 more than 10 % outside, none more than 20 % outside.
immediateRelease:
  - {note: all six >= Q+5, Q: 80, units: [86, 88, 90, 85, 87, 91], verdict: passes at S1}
  - {note: one of six below Q+5, only six units, Q: 80, units: [86, 88, 90, 84, 87, 91], verdict: "fails S1; S2 needs 12 units, 6 given"}
  - {note: S2 mean 83 >= 80 and none below 65, Q: 80, units: [86, 88, 90, 84, 87, 91, 78, 79, 80, 76, 77, 80], verdict: passes at S2}
  - {note: S2 one unit at 64 < Q-15, Q: 80, units: [86, 88, 90, 84, 87, 91, 78, 79, 80, 96, 77, 64], verdict: "fails S2; S3 needs 24 units"}
  - {note: S3 two units below Q-15 allowed, Q: 80, units: [86, 88, 90, 84, 87, 91, 78, 79, 80, 96, 77, 64, 85, 85, 85, 85, 85, 85, 85, 85, 85, 85, 85, 60], verdict: passes at S3}
  - {note: S3 a unit below Q-25, Q: 80, units: [86, 88, 90, 84, 87, 91, 78, 79, 80, 96, 77, 64, 85, 85, 85, 85, 85, 85, 85, 85, 85, 85, 95, 54], verdict: fails S3}
extendedRelease:
  - {note: L1 all within, limits: "60:20-40,240:45-70,480:80", units: [[25, 30, 35, 28, 33, 30], [50, 55, 60, 52, 58, 65], [85, 88, 90, 86, 92, 95]], verdict: passes at L1}
  - {note: L1 one unit at 42 above 40, six units, limits: "60:20-40,240:45-70,480:80", units: [[25, 30, 42, 28, 33, 30], [50, 55, 60, 52, 58, 65], [85, 88, 90, 86, 92, 95]], verdict: "fails L1; L2 needs 12 units"}
  - {note: L2 means within and none 10 % outside, limits: "60:20-40,240:45-70,480:80", units: [[25, 30, 42, 28, 33, 30, 25, 30, 35, 28, 33, 30], [50, 55, 60, 52, 58, 65, 50, 55, 60, 52, 58, 65], [85, 88, 90, 86, 92, 95, 85, 88, 90, 86, 92, 95]], verdict: passes at L2}
  - {note: L2 a unit at 69 below 80 by 11 at the last time, limits: "60:20-40,240:45-70,480:80", units: [[25, 30, 42, 28, 33, 30, 25, 30, 35, 28, 33, 30], [50, 55, 60, 52, 58, 65, 50, 55, 60, 52, 58, 65], [85, 88, 90, 86, 92, 95, 85, 88, 90, 86, 92, 69]], verdict: "fails L2; L3 needs 24 units"}
