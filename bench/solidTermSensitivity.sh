#!/bin/bash
# solidTermSensitivity.sh [-dx LIST] [-revolutions N] DIR: the power number's sensitivity to how the
# PSM solid term acts (issue 12; docs/validation.md). For each cell size (mm; default "2 1") the
# developed flow of bench/torqueBudget.sh (DIR/m<dx>, run first if missing) is continued N more
# revolutions (default 10) as it is and with one psm setting changed: coveredRelaxation 0.25 and
# 1, weighting localTau (Noble–Torczynski with each cell's LES τ) and volumeFraction (B = ε), each a
# clone (cloneCase -latestTime) in DIR/m<dx>-<variant>; then the last N − 2 revolutions' power
# number (mean ± s.d. of the revolution means) and the liquid budget's mismatch for each. Finished
# runs are not run again. Source etc/bashrc first; 2 mm about 2 min a variant, 1 mm about 5.
set -e
list="2 1" revolutions=10
while [ $# -gt 1 ]; do
    case $1 in
        -dx) list=$2; shift 2 ;;
        -revolutions) revolutions=$2; shift 2 ;;
        *) break ;;
    esac
done
dir=${1:?usage: solidTermSensitivity.sh [-dx LIST] [-revolutions N] DIR}
here=$(cd "$(dirname "$0")" && pwd)
for mm in $list; do
    base=$dir/m$mm
    [ -d "$base" ] || "$here/torqueBudget.sh" -dx "$mm" "$dir" > /dev/null
    last=$(ls -d "$base"/[0-9]* | sort -t/ -k3 -g | tail -1)
    end=$(awk -v t="${last##*/}" -v n="$revolutions" 'BEGIN { print t + 1.2 * n }')
    for v in base cr025 cr1 localTau volumeFraction; do
        c=$base-$v
        case $v in
            base) o= ;;
            cr025) o=fluid.psm.coveredRelaxation=0.25 ;;
            cr1) o=fluid.psm.coveredRelaxation=1 ;;
            *) o=fluid.psm.weighting=$v ;;
        esac
        [ -d "$c" ] || cloneCase -latestTime "$base" "$c" control.spinUp.endTime="$end" \
            control.spinUp.writeInterval="$end" $o > /dev/null
        grep -q "^End" "$c/log.spinUpFlow" 2>/dev/null ||
            (cd "$c" && /usr/bin/time -f "%e s wall" spinUpFlow >> log.spinUpFlow 2>&1)
        dev=$(ls "$c"/postProcessing/developedFlow/*/developedFlow.csv | sort -t/ -k4 -g | tail -1)
        awk -F, -v name="$mm mm, $v" 'FNR > 2 { n++; s += $5; s2 += $5 * $5; m += $17; m2 += $17 * $17 }
        END { a = s / n; b = m / n
              printf "%-24s Np %.4f +- %.4f, budget mismatch %+.4f +- %.4f (%d revolutions)\n", name, a,
                     sqrt(s2 / n - a * a > 0 ? s2 / n - a * a : 0), b, sqrt(m2 / n - b * b > 0 ? m2 / n - b * b : 0), n }' $dev
    done
done
