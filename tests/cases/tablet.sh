#!/bin/bash
# The compacted tablet in the vessel, the tutorial copied out of the tree: its Allrun -test
# presses pureApi's 200-particle bonded tablet, spins a 4 mm flow up and sets the tablet down on
# the vessel bottom, settled without flow, then couples it to the flow as one body for 0.1 s.
# Checked: it rests on the bowl with every bond it left the die with, the time folders carry its
# bonds (checksummed) and a continued run starts from the exact state written; bad hand-offs (a
# changed bonds file, no compaction case) are refused naming what to change, the case unchanged.
. "$(dirname "$0")/copyTutorial.sh" "$1" "$2" uspII/tablet tablet

./Allrun -test > allrun.out 2>&1 || { tail -30 allrun.out; fail "Allrun -test failed"; }
cd test/vessel || fail "no test/vessel"
for log in log.checkCase log.spinUpFlow log.dissolveTablet; do
  [ "$(tail -n 1 "$log")" = End ] || { tail -5 "$log"; fail "$log does not end with End"; }
done
grep -q "tablet (dissolveTablet): .*200 particles" log.checkCase || fail "checkCase does not describe the tablet"
grep -q "DEM .*(200 particles of the tablet" log.checkCase || fail "checkCase gives no DEM wall time for the tablet"
grep -q "the tablet.s body holds 200 of 200 particles" log.dissolveTablet || fail "the tablet is not one body to the flow"
tabletYaml=$(ls -d ../../compaction/test/compaction/[0-9]* | sort -g | tail -n 1)/tablet.yaml
pressed=$(sed -n '/^bonds:/,/^[a-z]/s/^  intact: \([0-9]*\).*/\1/p' "$tabletYaml")
settledLine=$(grep "Tablet set down and settled" log.dissolveTablet) || fail "no settling line"
echo "$settledLine"
settled=$(echo "$settledLine" | sed -n 's/.* \([0-9]*\) bonds intact.*/\1/p')
lowest=$(echo "$settledLine" | sed -n 's/.*lowest surface \([^ ]*\) mm.*/\1/p')
[ "$settled" = "$pressed" ] || fail "setting the tablet down broke bonds: $settled intact of the $pressed it was pressed with"
# On the bowl: under its rim (5 mm out) the bowl lies 0.25 mm above its lowest point; measured 0.138 mm.
awk -v z="$lowest" 'BEGIN { exit !(z > 0 && z < 0.3) }' || fail "the tablet's lowest surface is at $lowest mm, not on the bowl"
last=$(ls -d [0-9]* | sort -g | tail -n 1)
for f in U.pvti paddle.vtp particles.vtp liggghts.restart bonds.state time.yaml; do
  [ -s "$last/$f" ] || fail "$last/$f missing"
done
grep -q "name: bonds.state" "$last/time.yaml" || fail "bonds.state is not a checksummed state file of $last"
grep -q "releaseTime: 0.10" "$last/time.yaml" || { cat "$last/time.yaml"; fail "$last is not the end of the 0.1 s release"; }
grep -q "bondsIntact: $pressed" "$last/time.yaml" || fail "the flow broke bonds of the tablet at 100 rpm"
grep -q 'Name="coupling \[-\]"' "$last/particles.vtp" || fail "particles.vtp has no coupling mode"

# Continued from the last folder: the particle state and the bonds as written.
sed -i 's/^  endTime: 0.1$/  endTime: 0.15/' system/control.yaml
dissolveTablet > log.continued 2>&1 || { tail -20 log.continued; fail "the continued dissolveTablet failed"; }
grep -q "Particle state identical to the one written (200 particles)" log.continued ||
  fail "the continued run did not start from the particle state written"
next=$(ls -d [0-9]* | sort -g | tail -n 1)
[ "$next" != "$last" ] || fail "the continued run wrote no time folder"
grep -q "bondsIntact: $pressed" "$next/time.yaml" || fail "the continued run lost bonds"

# Bad hand-offs, each refused with the case unchanged.
snapshot() { find . -type f ! -name 'bad*.out' -exec md5sum {} + | sort; }
flowFolder=$(grep -l "application: spinUpFlow" [0-9]*/time.yaml | sort -g | tail -n 1 | cut -d/ -f1)
mkdir -p ../fresh && cp -r system "$flowFolder" ../fresh/ && cd ../fresh || fail "copy failed"
cp -r ../../compaction/test ../pressed && sed -i 's|case: .*|case: ../pressed|' system/dissolution.yaml
bonds=$(ls -d ../pressed/compaction/[0-9]* | sort -g | tail -n 1)/bonds.state
printf 'x' | dd of="$bonds" bs=1 seek=100 conv=notrunc 2> /dev/null
before=$(snapshot)
checkCase > bad1.out 2>&1 && { cat bad1.out; fail "checkCase accepted a changed bonds file"; }
grep -q "bonds.state" bad1.out || { cat bad1.out; fail "checkCase did not name bonds.state"; }
dissolveTablet > bad2.out 2>&1 && fail "dissolveTablet set down a tablet whose bonds file changed"
grep -q "bonds.state" bad2.out || { cat bad2.out; fail "dissolveTablet did not name bonds.state"; }
[ "$before" = "$(snapshot)" ] || fail "the refused run changed the case"
sed -i 's|case: .*|case: ../nowhere|' system/dissolution.yaml
dissolveTablet > bad3.out 2>&1 && fail "dissolveTablet ran without a compaction case"
grep -q "particles.tablet.case" bad3.out || { cat bad3.out; fail "dissolveTablet did not name particles.tablet.case"; }
[ "$(ls | grep -c '^[0-9]')" = 1 ] || fail "a refused run wrote a time folder"
echo "tablet tutorial: set down with all $pressed bonds at $lowest mm, one body in the flow, continued, bad hand-offs refused"
