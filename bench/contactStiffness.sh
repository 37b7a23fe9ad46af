#!/bin/bash
# contactStiffness.sh [-moduli LIST] [-count N] [-release T] DIR: what the coupled stage's contact
# stiffness changes (issue 14: "measure what each choice changes"). The coning tutorial's -test
# case (4 mm, 100 rpm, a developed flow made once in DIR/flow), then for each Young's modulus
# (Pa; default "6.13e6 1.94e6 6.13e5", the seed's and 1/sqrt(10), 1/10 of it) a heap of N spheres
# (default 300, r = 0.5 mm) settled for 1 s without flow and released for T s (default 0.5):
# the DEM steps a lattice step, the settled heap (mean height, distance from the axis, spread,
# fraction within 10 mm), the heap after the release, and the wall time. One thread.
set -e
moduli="6.13e6 1.94e6 6.13e5" count=300 release=0.5
while [ $# -gt 1 ]; do
    case $1 in
        -moduli) moduli=$2; shift 2 ;;
        -count) count=$2; shift 2 ;;
        -release) release=$2; shift 2 ;;
        *) break ;;
    esac
done
dir=${1:?usage: contactStiffness.sh [-moduli LIST] [-count N] [-release T] DIR}
src=${TABLETSIM_DIR:?source etc/bashrc first}/tutorials/uspII/coning/base/system
export OMP_NUM_THREADS=1
mkdir -p "$dir"
if [ ! -d "$dir/flow/system" ]; then
    mkdir -p "$dir/flow" && cp -r "$src" "$dir/flow/"
    for d in fluid control; do cp "$src/$d.test.yaml" "$dir/flow/system/$d.yaml"; done
fi
(cd "$dir/flow" && { [ -f log.spinUpFlow ] && [ "$(tail -n 1 log.spinUpFlow)" = End ] || spinUpFlow > log.spinUpFlow 2>&1; })
echo "modulus [Pa], DEM steps a lattice step, settled: mean height [mm], distance [mm], spread [mm], within 10 mm; after ${release} s: the same; wall [s]"
for E in $moduli; do
    c=$dir/E$E
    rm -rf "$c" && mkdir -p "$c" && cp -r "$dir/flow/system" "$c/"
    cp -r "$(grep -l 'developed: true' "$dir"/flow/[0-9]*/time.yaml | head -n 1 | xargs dirname)" "$c/"
    cat > "$c/system/control.yaml" <<EOC
format: 1
spinUp: {endTime: 20, writeInterval: 10}
dissolution: {endTime: $release, writeInterval: $release, sampleInterval: 0.05}
EOC
    cat > "$c/system/dissolution.yaml" <<EOD
format: 1
particles:
  heap: {count: $count, radius: 0.5e-3, density: 1100, spreadRadius: 6.0e-3, settleTime: 1.0}
contact: {youngsModulus: $E}
EOD
    start=$(date +%s.%N)
    (cd "$c" && dissolveTablet > log.dissolveTablet 2>&1) || { tail -5 "$c/log.dissolveTablet"; exit 1; }
    wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    sub=$(sed -n 's/.*; \([0-9]*\) steps of .* per lattice step.*/\1/p' "$c/log.dissolveTablet")
    settled=$(sed -n 's/^Heap settled in \([^ ]*\) s .*mean height \([^ ]*\) mm, mean distance from the axis \([^ ]*\) mm (spread \([^ ]*\) mm), \([^ ]*\) % within.*/\2 \3 \4 \5 (in \1 s)/p' "$c/log.dissolveTablet")
    after=$(sed -n 's/^Release time .*: mean height \([^ ]*\) mm, distance from the axis \([^ ]*\) mm (spread \([^ ]*\) mm, change [^)]*), \([^ ]*\) % within.*/\1 \2 \3 \4/p' "$c/log.dissolveTablet" | tail -n 1)
    echo "$E, $sub, $settled; $after; $wall"
done
