#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build everything and run every test.
# Suites: native build (warnings as errors), Catch2 via ctest, the headless OSMesa render
# and the desktop window under Xvfb, the WebAssembly build, the browser tests, then the soak,
# the native tests under ASan + UBSan and a short libFuzzer run (see docs/bad-input.md).
# Prints one summary line per suite and exits non-zero if any suite failed.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
jobs=$(nproc)
logdir="$here/build/test-logs"
mkdir -p "$logdir"
passed=0 failed=0
summary=()
record() {  # record NAME OK(0/1) DETAIL
  if [ "$2" = 0 ]; then passed=$((passed + 1)); summary+=("$1: ok — $3")
  else failed=$((failed + 1)); summary+=("$1: FAILED — $3"); fi
  echo "${summary[-1]}"
}
elapsed() { echo "$(( $(date +%s) - $1 )) s"; }

t=$(date +%s)
if scripts/setup.sh all >"$logdir/setup.log" 2>&1; then record setup 0 "$(elapsed "$t")"
else record setup 1 "see $logdir/setup.log"; tail -20 "$logdir/setup.log"; fi

# ---- native build ----
t=$(date +%s)
native_ok=1
if { [ -f build/native/build.ninja ] || cmake -S . -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release \
       -DFIVEBAR_WERROR=ON; } >"$logdir/native-build.log" 2>&1 &&
   cmake --build build/native -j"$jobs" >>"$logdir/native-build.log" 2>&1; then
  native_ok=0; record native-build 0 "$(elapsed "$t")"
else
  record native-build 1 "see $logdir/native-build.log"; grep -E "error|Error" "$logdir/native-build.log" | head -20
fi

# ---- Catch2 via ctest ----
if [ $native_ok = 0 ]; then
  t=$(date +%s)
  ctest --test-dir build/native -j"$jobs" --output-on-failure >"$logdir/ctest.log" 2>&1
  rc=$?
  line=$(grep -E "tests passed|tests failed" "$logdir/ctest.log" | tail -1)
  record ctest $rc "${line:-no result} ($(elapsed "$t"))"
  [ $rc = 0 ] || grep -E "Failed|FAILED|\*\*\*" "$logdir/ctest.log" | head -30
fi

# ---- headless render + desktop window ----
if [ $native_ok = 0 ]; then
  t=$(date +%s)
  out="$here/build/test-logs/headless"
  mkdir -p "$out"
  if bash tests/headless/run.sh "$out" >"$logdir/headless.log" 2>&1; then
    record headless 0 "$(grep -c '^ok' "$logdir/headless.log") checks ($(elapsed "$t"))"
  else
    record headless 1 "see $logdir/headless.log"; tail -15 "$logdir/headless.log"
  fi
fi

# ---- WebAssembly build ----
t=$(date +%s)
web_ok=1
# The size budget (issue 12): fivebar.wasm + fivebar.js within 450 KB (450,000 bytes) gzip -9.
budget=450000
if scripts/build-web.sh -DFIVEBAR_WERROR=ON >"$logdir/web-build.log" 2>&1; then
  web_ok=0
  sizes="" gz=0
  for f in fivebar.wasm fivebar.js; do
    fz=$(gzip -9c "build/web/site/$f" | wc -c)
    gz=$((gz + fz))
    sizes+="$f $(( $(stat -c %s "build/web/site/$f") / 1024 )) KB ($((fz / 1024)) KB gzip) "
  done
  if [ "$gz" -le "$budget" ]; then
    record web-build 0 "${sizes}wasm + js $gz of $budget bytes gzip ($(elapsed "$t"))"
  else
    record web-build 1 "wasm + js $gz bytes gzip, over the budget of $budget (${sizes% })"
  fi
else
  record web-build 1 "see $logdir/web-build.log"; grep -E "error" "$logdir/web-build.log" | head -20
fi

# ---- browser tests ----
if [ $web_ok = 0 ]; then
  t=$(date +%s)
  (cd tests/browser && node --test --test-concurrency=1 ./*.test.mjs) >"$logdir/browser.log" 2>&1
  rc=$?
  p=$(grep -E "^# pass" "$logdir/browser.log" | awk '{print $3}')
  f=$(grep -E "^# fail" "$logdir/browser.log" | awk '{print $3}')
  record browser $rc "${p:-0} passed, ${f:-?} failed ($(elapsed "$t"))"
  [ $rc = 0 ] || grep -E "^not ok|Error|assert" "$logdir/browser.log" | head -30
fi

# ---- soak: 10 million randomised steps through singularities (the short form is in ctest) ----
if [ $native_ok = 0 ]; then
  t=$(date +%s)
  build/native/tests/soak/fivebar_soak --steps 10000000 >"$logdir/soak.log" 2>&1
  rc=$?
  record soak $rc "$(grep -m1 -oE '^soak: [0-9]+ steps' "$logdir/soak.log" | cut -d' ' -f2) steps + $(grep -m1 -oE '3-RRR [0-9]+ steps' "$logdir/soak.log" | cut -d' ' -f2) 3-RRR steps, $(grep -m1 -oE 'max residual [^ ]+ m' "$logdir/soak.log"), $(grep -oE 'growth [0-9]+ kB' "$logdir/soak.log") RSS ($(elapsed "$t"))"
  [ $rc = 0 ] || tail -8 "$logdir/soak.log"
fi

# ---- sanitizers: the native tests under ASan + UBSan (build/asan) ----
t=$(date +%s)
scripts/sanitize.sh >"$logdir/sanitizers.log" 2>&1
rc=$?
record sanitizers $rc "$(grep -m1 '^sanitizers:' "$logdir/sanitizers.log" | sed 's/^sanitizers: //') ($(elapsed "$t"))"
[ $rc = 0 ] || tail -20 "$logdir/sanitizers.log"

# ---- ui-fuzz: the whole UI under random input for 100,000 frames, ASan + UBSan ----
# Two processes of 50,000 frames with different seeds, one per core (the fuzzer is single-
# threaded): the same number of frames in half the wall time.
t=$(date +%s)
if [ -x build/asan/fivebar-headless ]; then
  for seed in 1 2; do
    ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      LSAN_OPTIONS="suppressions=$PWD/tests/sanitize/lsan.supp:print_suppressions=0" \
      build/asan/fivebar-headless fuzz --frames 50000 --seed $seed >"$logdir/ui-fuzz-$seed.log" 2>&1 &
  done
  rc=0
  for _ in 1 2; do wait -n || rc=1; done
  record ui-fuzz $rc "$(for seed in 1 2; do grep -m1 -oE '^fuzz: [0-9]+ frames.*failures' "$logdir/ui-fuzz-$seed.log" | sed "s/^fuzz: /seed $seed: /"; done | paste -sd';') under ASan+UBSan ($(elapsed "$t"))"
  [ $rc = 0 ] || tail -10 "$logdir"/ui-fuzz-*.log
else
  record ui-fuzz 1 "build/asan/fivebar-headless missing (the sanitizer build failed?)"
fi

# ---- fuzz: each libFuzzer target for 45 s (build/fuzz) ----
t=$(date +%s)
scripts/fuzz.sh 45 >"$logdir/fuzz.log" 2>&1
rc=$?
record fuzz $rc "$(grep -c '^fuzz_.*crashes 0' "$logdir/fuzz.log") targets clean, $(grep -oE '^fuzz_[a-z]+: [0-9]+ execs' "$logdir/fuzz.log" | sed 's/ execs//' | paste -sd' ') execs ($(elapsed "$t"))"
[ $rc = 0 ] || tail -20 "$logdir/fuzz.log"

echo
echo "== Five-Bar Lab test summary =="
printf '%s\n' "${summary[@]}"
echo "summary: $passed passed, $failed failed"
[ $failed = 0 ]
