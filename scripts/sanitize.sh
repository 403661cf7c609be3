#!/usr/bin/env bash
# The native test suite under AddressSanitizer + UndefinedBehaviorSanitizer (g++):
#   scripts/sanitize.sh
# Builds build/asan (FIVEBAR_SANITIZE=address,undefined at -O1 -g0: half the build time of
# RelWithDebInfo, function names still in reports; warnings as errors; the apps too
# when Dear ImGui is present, so fivebar_ui and fivebar-headless are covered) and runs ctest
# there (Catch2 tests + the short soak), then the command-line bad-input checks with the
# sanitized fivebar-headless. Any sanitizer report aborts its process (halt_on_error,
# -fno-sanitize-recover=all) and is also searched for in the full ctest log.
# Prints one summary line; exits non-zero on a failed test or any report.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
# One run per build folder at a time (two test-all runs would clobber each other's build/logs).
mkdir -p build && exec 9>"build/.asan.lock" && flock 9
bdir=build/asan
jobs=$(nproc)
apps=OFF
[ -f third_party/imgui/imgui.cpp ] && apps=ON
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS="suppressions=$here/tests/sanitize/lsan.supp:print_suppressions=0"
mkdir -p "$bdir"
t=$(date +%s)
if [ ! -f "$bdir/build.ninja" ]; then
  cmake -S . -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g0" -DCMAKE_C_FLAGS_SANITIZE="-O1 -g0" -DCMAKE_CXX_COMPILER=g++ \
    -DFIVEBAR_SANITIZE=address,undefined -DFIVEBAR_WERROR=ON -DFIVEBAR_APPS=$apps \
    -DFIVEBAR_BENCH=OFF >"$bdir/configure.log" 2>&1 ||
    { echo "sanitizers: configure failed (see $bdir/configure.log)"; tail -20 "$bdir/configure.log"; exit 1; }
fi
if ! cmake --build "$bdir" -j"$jobs" >"$bdir/build.log" 2>&1; then
  echo "sanitizers: build failed (see $bdir/build.log)"; grep -E "error" "$bdir/build.log" | head -20; exit 1
fi
ctest --test-dir "$bdir" -j"$jobs" --output-on-failure --output-log "$bdir/ctest-full.log" >"$bdir/ctest.log" 2>&1
rc=$?
line=$(grep -E "tests passed|tests failed" "$bdir/ctest.log" | tail -1)
headless="skipped (no apps)"
if [ $apps = ON ]; then
  if bash tests/headless/bad_input.sh "$bdir/fivebar-headless" >"$bdir/bad_input.log" 2>&1; then
    headless="$(grep -c '^ok' "$bdir/bad_input.log") CLI bad-input checks ok"
  else
    headless="CLI bad-input checks FAILED (see $bdir/bad_input.log)"; rc=1
  fi
fi
reports=$(grep -cE "ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:" "$bdir/ctest-full.log" "$bdir/bad_input.log" 2>/dev/null |
          awk -F: '{s += $NF} END {print s + 0}')
[ "$reports" = 0 ] || rc=1
echo "sanitizers: ${line:-no result}; $headless; $reports sanitizer reports; apps $apps ($(( $(date +%s) - t )) s)"
[ $rc = 0 ] || grep -E "Failed|FAILED|ERROR: |runtime error:" "$bdir/ctest.log" "$bdir/ctest-full.log" | head -20
exit $rc
