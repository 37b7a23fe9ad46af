#!/bin/bash
# coupledStep.sh [-quick] [-dx DX] [-particles LIST] [-rpm RPM] [-steps N] [DIR]: the coupled
# step of dissolveTablet against the flow-only step of spinUpFlow on the same lattice (issue 14,
# docs/performance.md "Particles in the flow"). A case from tutorials/uspII/coning/base with the
# given cell size (m; default 0.5e-3), speed (85) and heap sizes (default "1000 10000"; above 1000
# the spheres shrink to keep the tutorial's solid volume, r = 0.5 mm (1000/n)^(1/3)): spinUpFlow
# from rest for N steps (default 100; its progress lines give the flow-only MLUPS), then for each
# heap dissolveTablet -anyFlow for N steps from that flow (its last log line splits the coupled
# step into lattice, particle mapping, DEM and exchange). One thread, one rank. -quick: 4 mm,
# 200 particles, 300 steps, under a minute. Last line:
#   RESULT coupled_fraction=<coupled MLUPS / flow-only MLUPS, the first heap> ...
# Source etc/bashrc first. 0.5 mm: 1.4e7 cells, about 1.1 GB and 10-20 min.
set -e
dx=0.5e-3 particles="1000 10000" rpm=85 steps=100 dir=
while [ $# -gt 0 ]; do
    case $1 in
        -quick) dx=4e-3 particles=200 steps=300; shift ;;
        -dx) dx=$2; shift 2 ;;
        -particles) particles=$2; shift 2 ;;
        -rpm) rpm=$2; shift 2 ;;
        -steps) steps=$2; shift 2 ;;
        *) dir=$1; shift ;;
    esac
done
src=${TABLETSIM_DIR:?source etc/bashrc first}/tutorials/uspII/coning/base
dir=${dir:-$(mktemp -d)}
export OMP_NUM_THREADS=1
flow=$dir/flow
rm -rf "$flow" && mkdir -p "$flow" && cp -r "$src/system" "$flow/" && rm -f "$flow"/system/*.test.yaml
cd "$flow"
sed -i "s/^rpm: .*/rpm: $rpm/; s/^  dx: .*/  dx: $dx/" system/fluid.yaml
dt=$(spinUpFlow -dry-run | sed -n 's/^  dt = \([^ ]*\) s.*/\1/p')
cells=$(spinUpFlow -dry-run | sed -n 's/^Lattice: .* = \([^ ]*\) cells.*/\1/p')
progress=$(awk -v c="$cells" 'BEGIN { printf "%.3g", 0.05 + 2e-7 * c }') # s: a few progress lines over the flow-only steps
end=$(awk -v n="$steps" -v dt="$dt" 'BEGIN { printf "%.9g", (n + 0.5) * dt }')
cat > system/control.yaml <<EOC
format: 1
progressInterval: $progress
spinUp: {endTime: $end, writeInterval: $end}
dissolution: {endTime: $end, writeInterval: $end, sampleInterval: $end}
EOC
spinUpFlow > log.spinUpFlow 2>&1
# The flow-only rate: the median of the progress lines' MLUPS (they time the steps only).
flowMlups=$(grep -o '[0-9.]* MLUPS' log.spinUpFlow | awk '{print $1}' | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}')
echo "lattice: dx = $dx m, $cells cells, dt = $dt s, $rpm rpm; flow only: $flowMlups MLUPS ($steps steps)"
first=
for n in $particles; do
    run=$dir/heap$n
    rm -rf "$run" && cp -r "$flow" "$run" && cd "$run"
    # A heap of n spheres of the solid volume of the tutorial's 1000 (r = 0.5 mm; smaller when
    # more, so the heap stays below the blade).
    radius=$(awk -v n="$n" 'BEGIN { r = 0.5e-3; if (n > 1000) r *= (1000 / n) ^ (1 / 3); printf "%.4g", r }')
    sed -i "s/^    count: .*/    count: $n/; s/^    radius: .*/    radius: $radius\n    settleTime: 0.01/" system/dissolution.yaml
    dissolveTablet -anyFlow > log.dissolveTablet 2>&1 || { tail -5 log.dissolveTablet; exit 1; }
    line=$(grep '^Coupled steps' log.dissolveTablet)
    read -r done wall lattice mapping dem exchange < <(echo "$line" |
        sed 's/Coupled steps: \([0-9]*\), wall time \([^ ]*\) s: lattice \([^ ]*\) %, particle mapping \([^ ]*\) %, DEM \([^ ]*\) %, exchange \([^ ]*\) %/\1 \2 \3 \4 \5 \6/')
    coupled=$(awk -v c="$cells" -v n="$done" -v w="$wall" 'BEGIN { printf "%.4g", c * n / w / 1e6 }')
    substeps=$(sed -n 's/.*; \([0-9]*\) steps of .* per lattice step.*/\1/p' log.dissolveTablet)
    echo "$n particles (r = $radius m): coupled $coupled MLUPS ($(awk -v a="$coupled" -v b="$flowMlups" 'BEGIN { printf "%.3f", a / b }') of flow only); lattice $lattice %, mapping $mapping %, DEM $dem % ($substeps DEM steps a lattice step), exchange $exchange %"
    [ -n "$first" ] || first="coupled_fraction=$(awk -v a="$coupled" -v b="$flowMlups" 'BEGIN { printf "%.3f", a / b }') particles=$n coupled_mlups=$coupled flow_mlups=$flowMlups dem_share=$(awk -v d="$dem" 'BEGIN { printf "%.3f", d / 100 }') dx=$dx rpm=$rpm"
done
echo "RESULT $first"
