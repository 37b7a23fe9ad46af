#!/bin/bash
# flowSweep.sh DIR: the 50 rpm sweep of docs/validation.md, made in DIR from tutorials/quickstart
# (source etc/bashrc first; several hours on 2 cores, ~1 GiB of disk). Then
#   bench/summariseSpinUp.sh -last 10 DIR/m2-*   bench/summariseSpinUp.sh -last 5 DIR/m1*
#   m1        1 mm, trt + Smagorinsky 0.14, Ma 0.17: from rest until developed (default
#             criterion), then on to 36 s (30 revolutions) without the early stop
#   m1-X      1 mm, continued from m1's developed folder for 8 revolutions with X = reg
#             (regularized), cs10, cs18 (Smagorinsky 0.10, 0.18)
#   m1-ma05   1 mm at latticeTipVelocity 0.05 (Ma 0.087) from rest to 24 s (20 revolutions)
#   m2-X      2 mm from rest to 48 s (40 revolutions) with X = base, ma05 (latticeTipVelocity
#             0.05: Ma 0.087), reg, cs10, cs18
#   m05       0.5 mm from rest, 1.5 revolutions (the spin-up transient)
set -e
dir=${1:?usage: flowSweep.sh DIR}
src=${TABLETSIM_DIR:?source etc/bashrc first}/tutorials/quickstart
mkdir -p "$dir" && cd "$dir"
fresh() { # name dx: a copy of the quickstart with its geometry
    rm -rf "$1" && mkdir "$1" && cp -r "$src/system" "$1/" && (cd "$1" && makeUspGeometry > log.makeUspGeometry)
    sed -i "s/dx: 1.0e-3/dx: $2/" "$1/system/fluid.yaml"
}
setEnd() { # case endTime writeInterval [noEarlyStop]
    sed -i "s/^  endTime: .*/  endTime: $2/; s/^  writeInterval: .*/  writeInterval: $3/" "$1/system/control.yaml"
    # (a window longer than the run: the trend test never stops it)
    [ -z "$4" ] || grep -q "window: 1000" "$1/system/control.yaml" ||
        sed -i 's/^spinUp:/spinUp:\n  developedFlow:\n    window: 1000/' "$1/system/control.yaml"
}
variant() { # case X
    case $2 in
        reg) sed -i 's/  type: trt/  type: regularized/' "$1/system/fluid.yaml" ;;
        cs10) sed -i 's/smagorinskyConstant: 0.14/smagorinskyConstant: 0.10/' "$1/system/fluid.yaml" ;;
        cs18) sed -i 's/smagorinskyConstant: 0.14/smagorinskyConstant: 0.18/' "$1/system/fluid.yaml" ;;
        ma05) sed -i 's/latticeTipVelocity: 0.1/latticeTipVelocity: 0.05/' "$1/system/fluid.yaml" ;;
    esac
}
run() { (cd "$1" && /usr/bin/time -f "%e s wall" spinUpFlow >> log.spinUpFlow 2>&1) || true; } # a divergence is a result

fresh m1 1.0e-3 && setEnd m1 60 12 && run m1
developed=$(ls -d m1/[0-9]* | sort -t/ -k2 -g | tail -1)
setEnd m1 36 12 noEarlyStop && run m1
for x in reg cs10 cs18; do
    rm -rf m1-$x && mkdir m1-$x && cp -r m1/system m1/constant "$developed" m1-$x/
    variant m1-$x $x && setEnd m1-$x 31.2 9.6 noEarlyStop && run m1-$x
done
fresh m1-ma05 1.0e-3 && variant m1-ma05 ma05 && setEnd m1-ma05 24 6 noEarlyStop && run m1-ma05
for x in base ma05 reg cs10 cs18; do
    fresh m2-$x 2.0e-3 && variant m2-$x $x && setEnd m2-$x 48 24 noEarlyStop && run m2-$x
done
fresh m05 0.5e-3 && setEnd m05 1.8 1.8 && run m05
