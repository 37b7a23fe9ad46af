#!/bin/bash
# plotProfiles.sh [-last N] [-heights "Z1 Z2 Z3"] [-function NAME] -o FILE.png LABEL=CASE...: the
# profiles (function object NAME, default comparisonLines) of spun-up cases side by side, as
# docs/validation.md shows them: u_theta/U_tip (top
# row) and u_z/U_tip (bottom row) against r at each height (mm; default 34.3 75 100: the blade,
# mid-vessel, near the sampling zone's top), each the mean over the last N completed revolutions
# (default 5) of the case's last start folder, one line per case. Needs awk and gnuplot
# (gnuplot-nox); the gnuplot script and the data are kept beside the PNG (FILE.png.gp, .dat).
last=5 heights="34.3 75 100" function=comparisonLines out=
while [ $# -gt 0 ]; do
    case $1 in
        -last) last=$2; shift 2 ;;
        -heights) heights=$2; shift 2 ;;
        -function) function=$2; shift 2 ;;
        -o) out=$2; shift 2 ;;
        -*) echo "plotProfiles.sh: unknown option $1 (valid: -last N, -heights \"Z...\", -function NAME, -o FILE.png)" >&2; exit 1 ;;
        *) break ;;
    esac
done
[ -n "$out" ] && [ $# -gt 0 ] || { echo "usage: plotProfiles.sh [-last N] [-heights \"Z...\"] [-function NAME] -o FILE.png LABEL=CASE..." >&2; exit 1; }
data=$out.dat
: > "$data"
labels=()
for pair in "$@"; do
    label=${pair%%=*} case=${pair#*=}
    [ "$label" != "$pair" ] || { echo "plotProfiles.sh: '$pair' is not LABEL=CASE" >&2; exit 1; }
    prof=$(ls "$case"/postProcessing/"$function"/*/profiles.csv 2>/dev/null | sort -t/ -k4 -g | tail -1)
    [ -n "$prof" ] || { echo "plotProfiles.sh: $case has no postProcessing/$function/*/profiles.csv" >&2; exit 1; }
    labels+=("$label")
    # One block per case (gnuplot index): z [mm], r [mm], mean u_theta/U_tip, mean u_z/U_tip.
    awk -F, -v last="$last" 'FNR > 1 { rev[FNR] = $1; line[FNR] = $0; if ($1 > top) top = $1 }
    END {
        for (i = 2; i <= FNR; i++) {
            if (rev[i] <= top - last) continue
            split(line[i], f, ",")
            k = sprintf("%.1f %.3f", f[3] * 1000, f[4] * 1000)
            if (!(k in n)) order[++m] = k
            ut[k] += f[9]; uz[k] += f[10]; n[k]++
        }
        for (j = 1; j <= m; j++) { k = order[j]; print k, ut[k] / n[k], uz[k] / n[k] }
    }' "$prof" >> "$data"
    printf '\n\n' >> "$data"
done
cols=$(echo $heights | wc -w)
{
    echo "set terminal pngcairo size $((420 * cols)),700 font ',10'"
    echo "set output '$out'"
    echo "set multiplot layout 2,$cols"
    echo "set grid; set xrange [0:50]; set key top right"
    for row in theta z; do
        for z in $heights; do
            if [ $row = theta ]; then
                echo "set title 'z = $z mm'; set ylabel 'u_θ / U_{tip}'; set yrange [0:0.6]"
                col=3
            else
                echo "set title 'z = $z mm'; set ylabel 'u_z / U_{tip}'; set yrange [-0.2:0.2]"
                col=4
            fi
            echo "set xlabel 'r (mm)'"
            plot="plot"
            for i in "${!labels[@]}"; do
                plot="$plot '$data' index $i using (\$1 == $z ? \$2 : 1/0):$col with lines lw 2 title '${labels[$i]}',"
            done
            echo "${plot%,}"
        done
    done
    echo "unset multiplot"
} > "$out.gp"
gnuplot "$out.gp"
