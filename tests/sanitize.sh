#!/bin/bash
# The unit tests (every GoogleTest executable: ctest label `unit`) under AddressSanitizer,
# LeakSanitizer and UndefinedBehaviorSanitizer. Configures BUILD with -DTABLETSIM_SANITIZE=ON
# (RelWithDebInfo at -O1), builds the target unitTests only, runs `ctest -L unit`. The whole-case
# shell tests are not run. Exits non-zero on a failed test or on any sanitizer report (printed
# with its test's output; all output in BUILD/Testing/Temporary/LastTest.log).
#   tests/sanitize.sh [-build DIR] [-j N] [-R REGEX]
# -build: the build folder (default build-sanitize); -j: compile jobs and tests at a time
# (default: the number of cores); -R: only the tests whose name matches (ctest -R).
set -euo pipefail
here=$(cd "${0%/*}/.." && pwd)
build=$here/build-sanitize jobs=$(nproc) regex=""
while [ $# -gt 0 ]; do
  case "$1" in
    -build) build=$(realpath -m "$2"); shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -R) regex=$2; shift 2 ;;
    -help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$1' (valid: -build, -j, -R, -help)" >&2; exit 1 ;;
  esac
done

# tests/sanitize.supp holds both kinds; each sanitizer refuses the other's entries.
mkdir -p "$build"
grep -E '^leak:' "$here/tests/sanitize.supp" > "$build/lsan.supp" || true
grep -vE '^(leak:|#|[[:space:]]*$)' "$here/tests/sanitize.supp" > "$build/ubsan.supp" || true
# A report ends the process with a non-zero status, so its test fails and ctest prints it. Leaks
# are checked, those of third-party code suppressed. Set before the build too: it runs each test
# executable to list its tests.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$build/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$build/ubsan.supp"

cmake -S "$here" -B "$build" -DTABLETSIM_SANITIZE=ON > "$build/log.cmake" 2>&1 || {
  echo "sanitize.sh: CMake configuration failed; see $build/log.cmake" >&2; tail -n 30 "$build/log.cmake" >&2; exit 1; }
cmake --build "$build" --target unitTests -j "$jobs" > "$build/log.build" 2>&1 || {
  echo "sanitize.sh: build failed; see $build/log.build" >&2; grep -E "error|Error" "$build/log.build" | head -n 30 >&2; exit 1; }

export OMP_NUM_THREADS=1
rc=0
ctest --test-dir "$build" -L unit ${regex:+-R "$regex"} --output-on-failure -j "$jobs" --timeout 900 || rc=$?

# A report from a process whose status nobody looked at still counts.
log=$build/Testing/Temporary/LastTest.log
if grep -qE 'runtime error:|ERROR: (Address|Leak)Sanitizer' "$log"; then
  echo "sanitize.sh: sanitizer reports in $log:" >&2
  grep -nE 'runtime error:|ERROR: (Address|Leak)Sanitizer' "$log" >&2
  [ $rc -ne 0 ] || rc=1
fi
[ $rc -eq 0 ] && echo "sanitize.sh: the unit tests are clean under ASan, LSan and UBSan"
exit $rc
