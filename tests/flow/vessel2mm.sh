#!/bin/bash
# The quickstart's flow at 2 mm for two revolutions from rest (about 25 s on one thread), its
# numbers against the reference run of 2026-12-18 (bench/torqueBudget.sh's case, OMP 1 thread):
# revolution 2's mean shaft torque 1.9800e-4 N m and kinetic energy 5.7055e-4 m2/s2, the sampling
# zone's mean u_theta over it 7.18e-5 m/s (the flow has barely reached it), and the liquid's
# books (dL/dt − wall − surface layer) within 2 % of the shaft's torque in both revolutions
# (measured −0.73 % and −0.63 %). The run is deterministic up to the machine's rounding, so the
# bounds (torque and energy 2 %, u_theta 5 %: it is small, so more sensitive to rounding) sit below the effects they must catch: the shaft
# turning in the solid layer above the surface added 12.6 % to the torque; a paddle at rest
# moves nothing. Usage: vessel2mm.sh SOURCE_DIR BIN_DIR
. "$(dirname "$0")/../cases/copyTutorial.sh" "$1" "$2" quickstart vessel2mm
rm -rf compaction postProcessing log.*
cat > system/fluid.yaml <<'YAML'
format: 1
rpm: 50
resolution:
  dx: 2.0e-3
latticeTipVelocity: 0.1
collision:
  type: trt
les:
  type: smagorinsky
  smagorinskyConstant: 0.14
precision: float
YAML
sed -i 's/^  endTime: .*/  endTime: 2.401/; s/^  writeInterval: .*/  writeInterval: 2.401/' system/control.yaml
makeUspGeometry > log.makeUspGeometry 2>&1 || { cat log.makeUspGeometry; fail "makeUspGeometry"; }
spinUpFlow > log.spinUpFlow 2>&1 || { cat log.spinUpFlow; fail "spinUpFlow at 2 mm"; }
dev=postProcessing/developedFlow/0/developedFlow.csv zone=postProcessing/samplingZone/0/samplingZone.csv
[ -f $dev ] && [ -f $zone ] || fail "developedFlow.csv or samplingZone.csv missing"
within() { # name value reference relative-bound
    awk -v n="$1" -v v="$2" -v r="$3" -v b="$4" 'BEGIN {
        d = (v - r) / r; printf "%-34s %.5g (reference %.5g, %+.2f %%, bound %g %%)\n", n, v, r, 100 * d, 100 * b
        exit !(d <= b && d >= -b) }' || fail "$1 is $2, not within $(awk -v b="$4" 'BEGIN { print 100 * b }') % of $3"
}
row2=$(awk -F, '$1 == 2' $dev)
[ -n "$row2" ] || fail "no revolution 2 in $dev"
within "revolution 2: shaft torque [N m]" "$(echo "$row2" | cut -d, -f4)" 1.9800e-4 0.02
within "revolution 2: kinetic energy" "$(echo "$row2" | cut -d, -f3)" 5.7055e-4 0.02
t1=$(awk -F, '$1 == 1 { print $2 }' $dev) t2=$(echo "$row2" | cut -d, -f2)
within "revolution 2: sampling zone u_theta" \
    "$(awk -F, -v a="$t1" -v b="$t2" 'NR > 1 && $1 > a && $1 <= b { s += $3; n++ } END { print s / n }' $zone)" 7.18e-5 0.05
awk -F, 'NR > 1 && $1 <= 2 {
    printf "revolution %d: the liquid'"'"'s books %.4g N m against the shaft'"'"'s %.4g (%+.2f %%)\n", $1, $16, $4, 100 * $17
    if ($17 > 0.02 || $17 < -0.02) bad = 1
} END { exit bad }' $dev || fail "the liquid's books are more than 2 % off the shaft's torque"
# The energy books in revolution 1 (the flow still near the blade): the paddle's power T w
# against the dissipation (solid terms; 2 rho nu S:S from the velocities) and dE/dt, measured
# -0.6 %, bound 3 %. (Later revolutions come out 14-16 % short at 2 mm: docs/validation.md.)
awk -F, '$1 == 1 { printf "revolution 1: dissipated and stored %.2f %% of the paddle'"'"'s power\n", 100 * (1 + $22)
    exit !($22 < 0.03 && $22 > -0.03) }' $dev || fail "revolution 1's energy books are more than 3 % off the paddle's power"
echo "2 mm flow: torque, kinetic energy, sampling zone and the liquid's books as the reference"
