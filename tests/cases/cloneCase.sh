#!/bin/bash
# cloneCase on the quickstart: overrides reach the clone's dictionaries (a key of the case, a
# key only in the defaults, a dictionary the case lacks) and checkCase accepts them; the source is
# left unchanged; time folders, logs and postProcessing/ stay behind unless -keepTimes or
# -latestTime; a misspelt key, a bad value or an existing DST is refused, exit status non-zero,
# naming the key and the valid keys, and leaves nothing behind.
. "$(dirname "$0")/copyTutorial.sh" "$1" "$2" quickstart src

# What a run leaves in a case: time folders, a half-written one, a log, postProcessing/, compaction/.
mkdir -p 0.5 1.25 2.5.tmp postProcessing/torque/0 compaction/0.01
printf 'format: 1\ntime: 0.5\n' > 0.5/time.yaml
printf 'format: 1\ntime: 1.25\n' > 1.25/time.yaml
echo 'time,torque' > postProcessing/torque/0/torque.csv
echo End > log.spinUpFlow
sourceSums() { (cd "$work/src" && find . -type f -exec md5sum {} + | sort); }
before=$(sourceSums)

# yamlValue FILE PARENT KEY: the value of KEY in the block under PARENT: (top level if PARENT is -)
yamlValue() {
  awk -v parent="$2" -v key="$3" '
    parent == "-" && $0 ~ "^" key ":" { sub("^" key ": *", ""); sub(" *#.*", ""); print; exit }
    parent != "-" && $0 ~ "^" parent ":" { inside = 1; next }
    inside && /^[^ #]/ { inside = 0 }
    inside && $0 ~ "^ +" key ":" { sub("^ +" key ": *", ""); sub(" *#.*", ""); print; exit }' "$1"
}

# 1. Overrides, no time folders.
cloneCase . ../clone fluid.resolution.dx=0.002 control.spinUp.endTime=10 fluid.rampTime=0.5 \
    dem.particleTypes.0.size.radius=4.0e-4 > "$work/clone.out" 2>&1 || { cat "$work/clone.out"; fail "cloneCase with overrides failed"; }
cat "$work/clone.out"
[ "$(yamlValue ../clone/system/fluid.yaml resolution dx)" = 0.002 ] || fail "fluid.resolution.dx not 0.002 in the clone"
[ "$(yamlValue ../clone/system/control.yaml spinUp endTime)" = 10 ] || fail "control.spinUp.endTime not 10 in the clone"
[ "$(yamlValue ../clone/system/fluid.yaml - rampTime)" = 0.5 ] || fail "fluid.rampTime (a default-only key) not 0.5"
[ "$(yamlValue ../clone/system/fluid.yaml - rpm)" = 50 ] || fail "fluid.rpm of the source not kept"
[ "$(yamlValue ../clone/system/dem.yaml - format)" = 1 ] || fail "system/dem.yaml not created with format: 1"
grep -q "^ *radius: 4.0e-4$" ../clone/system/dem.yaml || fail "dem.particleTypes.0.size.radius not 4.0e-4"
[ "$(yamlValue system/fluid.yaml resolution dx)" = 1.0e-3 ] || fail "the source's fluid.yaml changed"
grep -q "fluid: resolution.dx: 1.0e-3 -> 0.002" "$work/clone.out" || fail "the override was not reported as old -> new"
grep -q "fluid: rampTime: 0 (default) -> 0.5" "$work/clone.out" || fail "the default-only override was not reported"
for f in Allrun Allclean system/geometry.yaml system/decompose.yaml profiles/reference.csv; do
  cmp -s "$f" "../clone/$f" || fail "$f not copied unchanged"
done
[ -x ../clone/Allrun ] || fail "the clone's Allrun is not executable"
for f in 0.5 1.25 2.5.tmp postProcessing compaction log.spinUpFlow; do
  [ -e "../clone/$f" ] && fail "$f copied without -keepTimes"
done
grep -q "time folders kept: none" "$work/clone.out" || fail "no line saying which time folders were kept"
(cd ../clone && checkCase > "$work/checkClone.out" 2>&1) || { cat "$work/checkClone.out"; fail "checkCase rejects the clone"; }

# 2. Errors: nothing written, exit status non-zero, the message names the key and the valid keys.
for bad in fluid.resolution.celSize=1 fluid.rpmm=60 dem.particleTypes.3.massFraction=1 fluid.resolution=0.002 \
           nodict.key=1 'fluid.rpm=[1,'; do
  cloneCase . ../typo fluid.rpm=60 "$bad" > "$work/typo.out" 2>&1
  rc=$?
  cat "$work/typo.out"
  [ $rc -ne 0 ] || fail "cloneCase exited 0 on $bad"
  [ -e ../typo ] && fail "../typo was created although $bad is wrong"
  ls -d ../typo*.tmp > /dev/null 2>&1 && fail "cloneCase left a temporary behind for $bad"
done
cloneCase . ../typo fluid.resolution.celSize=1 > "$work/typo.out" 2>&1 && fail "cloneCase exited 0 on a misspelt key"
grep -q "system/fluid.yaml: error: unknown key 'resolution.celSize'" "$work/typo.out" || fail "the misspelt key is not named with its file"
grep -q "valid keys here: dx" "$work/typo.out" || fail "the valid keys are not listed"
cloneCase . ../typo fluid.rpmm=60 > "$work/typo.out" 2>&1
grep -q "valid keys here: .*latticeTipVelocity.*rpm" "$work/typo.out" || fail "the valid top-level keys are not listed"

# 3. An existing DST is refused and left as it was.
cloneSums=$(cd ../clone && find . -type f -exec md5sum {} + | sort)
cloneCase . ../clone fluid.rpm=75 > "$work/exists.out" 2>&1 && { cat "$work/exists.out"; fail "cloneCase overwrote an existing case"; }
cat "$work/exists.out"
grep -q "'../clone' exists" "$work/exists.out" || fail "the refusal does not name the existing DST"
[ "$(cd ../clone && find . -type f -exec md5sum {} + | sort)" = "$cloneSums" ] || fail "the existing DST was changed"

# 4. -keepTimes copies every time folder, compaction/ and postProcessing/; -latestTime the latest and compaction/.
cloneCase . ../kept -keepTimes > "$work/kept.out" 2>&1 || { cat "$work/kept.out"; fail "cloneCase -keepTimes failed"; }
for f in 0.5/time.yaml 1.25/time.yaml postProcessing/torque/0/torque.csv compaction/0.01; do
  [ -e "../kept/$f" ] || fail "-keepTimes did not copy $f"
done
for f in 2.5.tmp log.spinUpFlow; do [ -e "../kept/$f" ] && fail "-keepTimes copied $f"; done
grep -q "time folders kept: 0.5, 1.25" "$work/kept.out" || { cat "$work/kept.out"; fail "-keepTimes does not report the time folders"; }
cloneCase . ../latest -latestTime > "$work/latest.out" 2>&1 || { cat "$work/latest.out"; fail "cloneCase -latestTime failed"; }
[ -e ../latest/1.25/time.yaml ] && [ -d ../latest/compaction ] || fail "-latestTime did not copy 1.25/ and compaction/"
[ -e ../latest/0.5 ] || [ -e ../latest/postProcessing ] && fail "-latestTime copied more than the latest time"
cloneCase . ../both -keepTimes -latestTime > /dev/null 2>&1 && fail "-keepTimes with -latestTime accepted"

# 5. -help, -dry-run; the source never changed.
cloneCase -help | grep -q "Usage: cloneCase" || fail "-help prints no usage"
cloneCase . ../dry fluid.rpm=75 -dry-run > "$work/dry.out" 2>&1 || { cat "$work/dry.out"; fail "-dry-run failed"; }
grep -q "fluid: rpm: 50 -> 75" "$work/dry.out" || fail "-dry-run does not print the override"
[ -e ../dry ] && fail "-dry-run wrote the clone"
[ "$(sourceSums)" = "$before" ] || fail "cloneCase changed the source case"
echo "cloneCase: all checks passed"
