#!/bin/bash
# tutorials/compaction/pureApi -test copied out of the tree: runs, writes every output,
# conserves particle count and mass through pour, press and eject, draws an unloading branch and
# leaves the residual (plastic) displacement the seed's EEPA gives; a run continued from
# the poured bed and a run on 2 ranks end within solid fraction ± 1 % and maximum force ± 5 %.
set -u
src=$1
. "$src/etc/bashrc"
export PATH="$2:$PATH" OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/tutorials/compaction/pureApi" "$work/"
cd "$work/pureApi" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

./Allrun -test > allrun.out 2>&1 || { cat allrun.out; tail -30 test/log.compactTablet; fail "Allrun -test failed"; }
cd test || exit 1
log=log.compactTablet
[ "$(tail -n 1 $log)" = End ] || fail "$log does not end with End"
grep -q "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0" $log || fail "LIGGGHTS screen output is not in $log"
[ -s compaction/liggghts/in.compaction ] || fail "the generated input is not saved"
grep -q "^pair_style gran model edinburgh/stiffness" compaction/liggghts/in.compaction || fail "in.compaction lacks the pair style"
fill=$(sed -n 's/^Fill: \([0-9]*\) particles, \([0-9.e+-]*\) kg.*/\1 \2/p' $log)
[ -n "$fill" ] || fail "no Fill line"
n=0
while read -r count mass; do
  n=$((n + 1))
  [ "$count $mass" = "$fill" ] || awk -v a="$count $mass" -v b="$fill" 'BEGIN { split(a, x); split(b, y);
    exit !(x[1] == y[1] && (x[2] - y[2])^2 < (1e-12 * y[2])^2) }' ||
    fail "stage $n holds $count particles, $mass kg; the fill was $fill"
done < <(sed -n 's/^Wrote compaction\/[^ ]* ([a-z]*): \([0-9]*\) particles, \([0-9.e+-]*\) kg/\1 \2/p' $log)
[ $n = 3 ] || fail "expected 3 time folders (poured, pressed, ejected), found $n"
last=$(ls -d compaction/[0-9]* | sort -g | tail -n 1)
for f in tablet.yaml particles.vtp liggghts.restart time.yaml; do [ -s "$last/$f" ] || fail "$last/$f missing"; done
for f in punch.csv heckel.yaml force-displacement.png heckel.png; do
  [ -s postProcessing/compaction/0/$f ] || fail "postProcessing/compaction/0/$f missing"
done
head -n 1 postProcessing/compaction/0/punch.csv | grep -q '^time \[s\],upper punch displacement \[m\],upper punch force \[N\],lower punch force \[N\],die wall radial pressure \[Pa\],upper punch pressure \[MPa\]' ||
  fail "punch.csv columns"
v() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$last/tablet.yaml"; }
# EEPA with the seed's k2/k1 = 40 unloads 1.7 % of each overlap: the punch comes free after about 1 %
# of its travel (measured 99.2 %); an elastic bed (no plastic overlap) would give back most of it.
awk -v r="$(v residualDisplacement)" -v m="$(v maximumDisplacement)" 'BEGIN { exit !(m > 0 && r >= 0.98 * m && r <= 0.999 * m) }' ||
  fail "residual displacement $(v residualDisplacement) of $(v maximumDisplacement) is outside 98 - 99.9 % (measured 99.2 %)"
# The stop defines the solid fraction at the punch's lowest point: the last step lands on it.
awk -v f="$(v solidFractionAtMaximumForce)" 'BEGIN { exit !((f - 0.8)^2 < 1e-8) }' ||
  fail "solid fraction at the stop $(v solidFractionAtMaximumForce), the stop is 0.8 (to 1e-4)"
awk -v r="$(v residualDisplacement)" -v m="$(v maximumDisplacement)" -v f="$(v residualDisplacementFraction)" \
  'BEGIN { exit !((f - r / m)^2 < 1e-12) }' || fail "tablet.yaml residualDisplacementFraction $(v residualDisplacementFraction)"
# The curve has an unloading branch: samples of the unloading punch with a force between the one
# at the end of the hold and zero (not a jump from one to the other in a single sample).
branch=$(awk -F, 'NR > 1 && ($8 == 1 || $8 == 2) { held = $3 } NR > 1 && $8 == 3 && $3 > 0 && $3 < held { n++ } END { print n + 0 }' \
  postProcessing/compaction/0/punch.csv)
[ "$branch" -ge 3 ] || fail "the unloading branch of punch.csv has $branch samples between the held force and zero"
awk -v f="$(v maximumPunchForce)" 'BEGIN { exit !(f > 0) }' || fail "no punch force"
grep -q "yieldPressure" postProcessing/compaction/0/heckel.yaml || fail "heckel.yaml lacks yieldPressure"
echo "pureApi -test: $fill conserved; residual $(v residualDisplacement) of $(v maximumDisplacement) m" \
  "($(awk -v f="$(v residualDisplacementFraction)" 'BEGIN { printf "%.1f", 100 * f }') %), unloading branch of $branch samples"

# Restart: the poured bed continued gives the identical particle state, and a tablet within solid
# fraction ± 1 % and maximum force ± 5 % of the uninterrupted one (the differences are printed).
v1() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$1.$2"; }
cp "$last/tablet.yaml" ../tablet.uninterrupted
cd .. && cp -r test restarted && cd restarted || exit 1
for d in $(ls -d compaction/[0-9]* | sort -g | tail -n 2); do rm -rf "$d"; done
rm -f log.compactTablet
compactTablet > log.compactTablet 2>&1 || { tail -20 log.compactTablet; fail "the restarted compactTablet failed"; }
grep -q "^Continuing from the poured bed" log.compactTablet || fail "the restart did not continue from the poured bed"
grep -q "^Particle state identical to the one written" log.compactTablet || fail "the restart did not check the particle state"
rlast=$(ls -d compaction/[0-9]* | sort -g | tail -n 1)
[ "$(basename "$rlast")" = "$(basename "$last")" ] || fail "restarted run ended at $rlast, the uninterrupted at $last"
cmp() {  # name a b tolerance(relative): prints, fails beyond the tolerance
  awk -v n="$1" -v a="$2" -v b="$3" -v t="$4" 'BEGIN { d = (b - a) / a; printf "%s: %s vs %s (%+.3f %%)\n", n, a, b, 100 * d;
    exit !(d * d <= t * t) }'
}
u() { sed -n "s/^$1: \([^ ]*\).*/\1/p" ../tablet.uninterrupted; }
r() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$rlast/tablet.yaml"; }
cmp "restart solid fraction at maximum force" "$(u solidFractionAtMaximumForce)" "$(r solidFractionAtMaximumForce)" 0.01 ||
  fail "restarted solid fraction"
cmp "restart solid fraction after ejection" "$(u solidFraction)" "$(r solidFraction)" 0.01 || fail "restarted solid fraction"
cmp "restart maximum punch force" "$(u maximumPunchForce)" "$(r maximumPunchForce)" 0.05 || fail "restarted maximum force"
cmp "restart held punch force" "$(u heldPunchForce)" "$(r heldPunchForce)" 0.05 || fail "restarted held force"
echo "restart: identical particle state; tablet within solid fraction ± 1 % and maximum force ± 5 %"

# 2 ranks: the same tablet as 1 rank within solid fraction ± 1 % and maximum force ± 5 %.
cd .. && cp -r test parallel && cd parallel || exit 1
rm -rf compaction postProcessing log.*
printf 'format: 1\nnumberOfRanks: 2\n' > system/decompose.yaml
. "$TABLETSIM_DIR/etc/RunFunctions"
# shellcheck disable=SC2046
mpirun -np 2 $(mpirunOptions 2) compactTablet -parallel > log.compactTablet 2>&1 ||
  { tail -20 log.compactTablet; fail "compactTablet on 2 ranks failed"; }
grep -q "^Ranks *: 2" log.compactTablet || fail "not run on 2 ranks"
plast=$(ls -d compaction/[0-9]* | sort -g | tail -n 1)
p() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$plast/tablet.yaml"; }
cmp "2 ranks solid fraction at maximum force" "$(u solidFractionAtMaximumForce)" "$(p solidFractionAtMaximumForce)" 0.01 ||
  fail "2 ranks: solid fraction"
cmp "2 ranks solid fraction after ejection" "$(u solidFraction)" "$(p solidFraction)" 0.01 || fail "2 ranks: solid fraction"
cmp "2 ranks maximum punch force" "$(u maximumPunchForce)" "$(p maximumPunchForce)" 0.05 || fail "2 ranks: maximum force"
echo "2 ranks: the same tablet as 1 rank within the tolerances"
