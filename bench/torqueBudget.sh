#!/bin/bash
# torqueBudget.sh [-dx LIST] [-revolutions N] [-last K] DIR: the paddle's torque against the
# liquid's books (issue 12, docs/validation.md "The torque against the liquid's books"). For each
# cell size (mm; default "2 1") a clone of tutorials/quickstart in DIR/m<dx>, spun up from rest for
# N revolutions at 50 rpm (default 40 at 2 mm, 20 at 1 mm: the developed-flow stop is off, window
# 1000), then over the last K revolutions (default 10) the mean ± s.d. of the revolution means of:
# the shaft's torque (the exchange over all of the paddle's cells) and its power number, the
# paddle's torque on the liquid as the liquid's cells receive it, the wall's and the surface
# layer's, the rate of the liquid's angular momentum, and the liquid budget (rate − wall −
# surface) with its mismatch to the shaft's torque. A finished case is not run again; a stopped
# one continues from its time folders. Source etc/bashrc first; 2 mm takes 5–10 min, 1 mm about
# 10 min on 2 cores.
set -e
list="2 1" revolutions= last=10
while [ $# -gt 1 ]; do
    case $1 in
        -dx) list=$2; shift 2 ;;
        -revolutions) revolutions=$2; shift 2 ;;
        -last) last=$2; shift 2 ;;
        *) break ;;
    esac
done
dir=${1:?usage: torqueBudget.sh [-dx LIST] [-revolutions N] [-last K] DIR}
src=${TABLETSIM_DIR:?source etc/bashrc first}/tutorials/quickstart
mkdir -p "$dir"
for mm in $list; do
    c=$dir/m$mm
    n=${revolutions:-$(awk -v d="$mm" 'BEGIN { print (d >= 2 ? 40 : 20) }')}
    end=$(awk -v n="$n" 'BEGIN { print 1.2 * n + 0.001 }') # 1.2 s a revolution at 50 rpm
    dx=$(awk -v d="$mm" 'BEGIN { printf "%g", d * 1e-3 }')
    [ -d "$c" ] || cloneCase "$src" "$c" fluid.resolution.dx="$dx" control.spinUp.endTime="$end" \
        control.spinUp.writeInterval=12 control.spinUp.developedFlow.window=1000 > /dev/null
    if ! grep -q "^End" "$c/log.spinUpFlow" 2>/dev/null; then
        (cd "$c" && { [ -f constant/geometry/vessel.stl ] || makeUspGeometry > log.makeUspGeometry; } &&
            /usr/bin/time -f "%e s wall" spinUpFlow >> log.spinUpFlow 2>&1)
    fi
    dev=$(ls "$c"/postProcessing/developedFlow/*/developedFlow.csv | sort -t/ -k4 -g)
    awk -F, -v last="$last" -v name="$mm mm" 'FNR > 1 { r[$1] = $0; if ($1 > n) n = $1 }
    END {
        split("4 5 12 13 14 15 16 17", col, " ")
        split("shaft torque [N m]|Np|paddle on the liquid|wall on the liquid|surface layer on the liquid|dL/dt of the liquid|liquid budget|budget mismatch", label, "|")
        for (k = n - last + 1; k <= n; k++) {
            split(r[k], v, ",")
            for (c = 1; c <= 8; c++) { s[c] += v[col[c]]; s2[c] += v[col[c]] ^ 2 }
        }
        printf "%s, revolutions %d-%d:\n", name, n - last + 1, n
        for (c = 1; c <= 8; c++) {
            m = s[c] / last; sd = s2[c] / last - m * m
            printf "  %-28s %11.4e +- %.2e\n", label[c], m, sqrt(sd > 0 ? sd : 0)
        }
    }' $dev
    grep "s wall" "$c/log.spinUpFlow" | tail -1 | sed 's/^/  /'
done
