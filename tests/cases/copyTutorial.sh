# Sourced by the whole-case tests: usage  . copyTutorial.sh SOURCE_DIR BIN_DIR TUTORIAL [NAME]
# Sets up tabletsim from SOURCE_DIR with the executables of BIN_DIR first on PATH, copies
# tutorials/TUTORIAL out of the tree (as users copy tutorials) into a temporary folder that is
# removed on exit, and enters the copy. Defines fail().
set -u
src=$1
. "$src/etc/bashrc"
export PATH="$2:$PATH"  # the build under test, wherever it is
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/tutorials/$3" "$work/${4:-$3}"
cd "$work/${4:-$3}" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
