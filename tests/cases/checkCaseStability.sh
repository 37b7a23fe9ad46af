#!/bin/bash
# checkCase judges the flow settings by the measured stability map (etc/stabilityMap.yaml):
# the quickstart lattice (tau - 1/2 = 1.1e-3, Ma = 0.17) with BGK and no LES is refused with the
# operator to choose; with that operator it passes.
. "$(dirname "$0")/copyTutorial.sh" "$1" "$2" quickstart case

cat > system/fluid.yaml <<'YAML'
format: 1
rpm: 50
resolution:
  dx: 1.0e-3
latticeTipVelocity: 0.1
collision:
  type: bgk
les:
  type: none
YAML
checkCase > bgk.out 2>&1 && { cat bgk.out; fail "BGK without LES at tau - 1/2 = 1.1e-3 was accepted"; }
cat bgk.out | grep -A1 "stability"
grep -q "stability: REFUSED" bgk.out || fail "no stability refusal"
grep -q "collision.type: regularized" bgk.out || fail "the stable operator is not named"
grep -q "les: {type: smagorinsky" bgk.out || fail "LES is not offered"

sed -i 's/type: bgk/type: regularized/' system/fluid.yaml
checkCase > regularized.out 2>&1 || { cat regularized.out; fail "the regularised operator was refused"; }
grep -q "stability: inside the measured map" regularized.out || fail "no stability verdict"
echo "bgk refused, regularized accepted at the quickstart lattice"
