#!/bin/bash
# compareProfiles as a user runs it: the numbers of issue 5, acceptance item 2 (f2 = 64.6, f1 = 10.0,
# 11.1 with the files swapped), a bad file refused with its line, and the 12-unit tutorial with plots.
set -u
src=$1 exe=$2
data="$src/tests/analysis/data"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out=$("$exe" "$data/acceptance/reference.csv" "$data/acceptance/test.csv") || { echo "$out"; fail "compareProfiles failed"; }
echo "$out" | grep -q '^    f2 = 64\.6$' || { echo "$out"; fail "f2 is not 64.6"; }
echo "$out" | grep -q '^    f1 = 10\.0$' || { echo "$out"; fail "f1 is not 10.0"; }
[ "$(echo "$out" | tail -n 1)" = End ] || fail "no End line"
out=$("$exe" "$data/acceptance/test.csv" "$data/acceptance/reference.csv") || fail "swapped run failed"
echo "$out" | grep -q '^    f1 = 11\.1$' || { echo "$out"; fail "f1 swapped is not 11.1"; }
echo "$out" | grep -q '^    f2 = 64\.6$' || fail "f2 swapped is not 64.6"
# The same numbers for scripts.
"$exe" "$data/acceptance/reference.csv" "$data/acceptance/test.csv" -format csv > "$work/r.csv" || fail "csv run failed"
grep -q '^comparisons\.1\.f2,64\.6256' "$work/r.csv" || { cat "$work/r.csv"; fail "csv lacks f2"; }
"$exe" "$data/acceptance/reference.csv" "$data/acceptance/test.csv" -output "$work/r.yaml" > /dev/null || fail "yaml run failed"
grep -q 'f1: 10$' "$work/r.yaml" || { cat "$work/r.yaml"; fail "yaml lacks f1"; }

# Bad input: exit 1 and the file and line in the message.
if "$exe" "$data/bad/textValue.csv" > "$work/bad.out" 2>&1; then fail "a bad file was accepted"; fi
grep -q "textValue.csv:3: error: column 'unit1': 'twenty' is not a number" "$work/bad.out" || { cat "$work/bad.out"; fail "no line in the message"; }
if "$exe" "$data/rules/ref.csv" "$data/rules/testOtherGrid.csv" > "$work/grid.out" 2>&1; then fail "different grids accepted"; fi
grep -q -- "-common-points" "$work/grid.out" || fail "the grid refusal does not name -common-points"

# The tutorial, copied out of the tree as users do, through the whole analysis with plots.
. "$src/etc/bashrc"
export PATH="$(dirname "$exe"):$PATH"
cp -r "$src/tutorials/profiles" "$work/"
( cd "$work/profiles" && ./Allrun ) > "$work/allrun.out" 2>&1 || { cat "$work/allrun.out" "$work/profiles/log.compareProfiles"; fail "tutorials/profiles Allrun failed"; }
log="$work/profiles/log.compareProfiles"
[ "$(tail -n 1 "$log")" = End ] || fail "log.compareProfiles does not end with End"
for png in profiles units fits; do
  [ -s "$work/profiles/analysis/$png.png" ] || fail "analysis/$png.png missing"
  [ "$(head -c 4 "$work/profiles/analysis/$png.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$png.png is not a PNG"
done
for key in bcaLower upperBound weibull S1 mdt_min; do grep -q "$key" "$log" || fail "log lacks $key"; done
echo "compareProfiles: acceptance numbers, bad input and the tutorial checked"
