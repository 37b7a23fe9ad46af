#!/bin/bash
# Tabletability of the pureApi tutorial's -test fill (200 particles): the dry bond strength is
# calibrated so that the diametral test gives TARGET Pa at the calibration punch force, then the
# tensile strength is predicted at other punch forces with that bond strength and fitted by
# Ryshkewitch-Duckworth, sigma = sigma0 exp(-b porosity) (porosity = 1 - the union-of-spheres solid
# fraction of the ejected tablet). Each run is a case under OUT (reused when it is complete).
#   bench/tabletability.sh [-out DIR] [-target PA] [-force N] [-forces "N N N"] [-strength PA]
# Writes OUT/tabletability.csv, OUT/tabletability.png and OUT/summary.txt.
set -euo pipefail
here=$(cd "${0%/*}/.." && pwd)
. "$here/etc/bashrc"
out=$PWD/tabletability target=8000 force=15 forces="6 10 22" strength=3.0e5
while [ $# -gt 0 ]; do
  case "$1" in
    -out) out=$(realpath -m "$2"); shift 2 ;;
    -target) target=$2; shift 2 ;;
    -force) force=$2; shift 2 ;;
    -forces) forces=$2; shift 2 ;;
    -strength) strength=$2; shift 2 ;;
    -help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tabletability.sh: unknown option '$1' (valid: -out, -target, -force, -forces, -strength)" >&2; exit 1 ;;
  esac
done
mkdir -p "$out"
tutorial=$here/tutorials/compaction/pureApi

# One compaction at punch force F with bond strength S, then its diametral test; prints
# "F S solidFraction tensileStrength failure form".
run() {
  local F=$1 S=$2 case=$out/F$1_S$2
  if [ ! -f "$case/done" ]; then
    rm -rf "$case"; mkdir -p "$case/system"
    cp "$tutorial/system/dem.yaml" "$case/system/"
    cat >> "$case/system/dem.yaml" <<EOF
bonds:
  type: parallel
  pairs:
    - {types: [api, api], youngsModulus: contact, shearStiffnessRatio: 0.4, tensileStrength: $S, shearStrength: $S}
EOF
    sed -e "s/^  stop: .*/  stop: {type: force, value: $F}/" "$tutorial/system/compression.test.yaml" > "$case/system/compression.yaml"
    ( cd "$case" && compactTablet > log.compactTablet 2>&1 && strengthTest > log.strengthTest 2>&1 ) ||
      { echo "tabletability.sh: the run in $case failed (see its logs)" >&2; return 1; }
    touch "$case/done"
  fi
  local t; t=$(ls -d "$case"/compaction/[0-9]* | sort -g | tail -n 1)
  local y="$case/postProcessing/strengthTest/$(basename "$t")/strength.yaml"
  v() { sed -n "s/^$1: \([^ ]*\).*/\1/p" "$2"; }
  echo "$F $S $(v solidFraction "$t/tablet.yaml") $(v tensileStrength "$y") $(v failure "$y" | tr ' ' _) $(v form "$t/tablet.yaml")"
}

# Calibration: the tensile strength is close to proportional to the bond strength; two secant
# steps on log-log bring it to the target.
echo "Calibration at a punch force of $force N to a tensile strength of $target Pa"
s0=$strength
r0=$(run "$force" "$s0"); echo "  $r0"
st0=$(echo "$r0" | awk '{ print $4 }')
s1=$(awk -v s="$s0" -v a="$st0" -v t="$target" 'BEGIN { printf "%.4g", s * t / a }')
r1=$(run "$force" "$s1"); echo "  $r1"
st1=$(echo "$r1" | awk '{ print $4 }')
s2=$(awk -v s0="$s0" -v s1="$s1" -v a0="$st0" -v a1="$st1" -v t="$target" 'BEGIN {
  m = (log(a1) - log(a0)) / (log(s1) - log(s0)); if (m <= 0) m = 1
  printf "%.4g", exp(log(s1) + (log(t) - log(a1)) / m) }')
r2=$(run "$force" "$s2"); echo "  $r2"
calibrated=$s2
echo "$r2" | awk -v t="$target" '{ printf "calibrated bond strength %s Pa: tensile strength %s Pa, %+.1f %% of the target\n", $2, $4, 100 * ($4 / t - 1) }' | tee "$out/summary.txt"

# Prediction at the other forces with the calibrated bond strength, then the fit.
echo "force [N],bond strength [Pa],solid fraction [-],porosity [-],tensile strength [Pa],failure,form" > "$out/tabletability.csv"
for F in $forces $force; do
  r=$(run "$F" "$calibrated"); echo "  $r"
  echo "$r" | awk '{ printf "%s,%s,%s,%.6f,%s,%s,%s\n", $1, $2, $3, 1 - $3, $4, $5, $6 }' >> "$out/tabletability.csv"
done
awk -F, 'NR > 1 && $5 > 0 { n++; x = $4; y = log($5); sx += x; sy += y; sxx += x * x; sxy += x * y; Y[n] = y; X[n] = x }
  END { b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = (sy - b * sx) / n
    for (i = 1; i <= n; i++) { e = Y[i] - a - b * X[i]; ss += e * e; st += (Y[i] - sy / n)^2 }
    printf "Ryshkewitch-Duckworth over %d tablets: sigma0 = %.4g Pa, b = %.4g, R^2 = %.4f\n", n, exp(a), -b, 1 - ss / st
    printf "%.6g %.6g\n", exp(a), -b > "/dev/stderr" }' "$out/tabletability.csv" 2> "$out/fit.txt" | tee -a "$out/summary.txt"
read -r s0fit bfit < "$out/fit.txt"
gnuplot <<EOF
set terminal pngcairo size 900,600 noenhanced
set output '$out/tabletability.png'
set datafile separator ','
set logscale y
set xlabel 'porosity of the ejected tablet [-]'
set ylabel 'tensile strength (diametral test) [Pa]'
set title 'pureApi -test: bond strength $calibrated Pa calibrated to $target Pa at $force N'
set grid
plot '$out/tabletability.csv' skip 1 using 4:5 with points pt 7 ps 1.5 title 'diametral tests', \
     $s0fit*exp(-$bfit*x) with lines lw 2 title sprintf('Ryshkewitch-Duckworth: %.3g exp(-%.3g e)', $s0fit, $bfit)
EOF
echo "Wrote $out/tabletability.csv, $out/tabletability.png, $out/summary.txt"
