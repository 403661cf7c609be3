#!/usr/bin/env bash
# The benchmark (issue 8): builds what it needs, runs every benchmark once and prints ONE
# table, each figure beside its target (pass/fail) and a baseline measured in the same run;
# writes build/bench/bench.json. Not a test: it exits 0 when a target is missed.
#   native  build/native (Release, reused): fivebar_bench, fivebar-headless render timing,
#           the `simulate` command end to end (20 s PI-D at 1 kHz output) against the same run
#           in Simbody (build/validation/.../fivebar_simbody, as scripts/validate.sh builds it)
#   wasm    build/web (emsdk.env + the CMake toolchain, as scripts/build-web.sh): the site and
#           fivebar_bench.js under node
#   browser headless Chromium on a copy of the site (tests/bench/browser_bench.mjs)
# Usage: scripts/bench.sh            (a second run only rebuilds what changed)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
out="$here/build/bench"
mkdir -p "$out"
jobs=$(nproc)
t_start=$(date +%s)
step() { echo "bench: $*" >&2; }
# Every measurement runs at a real-time priority when allowed (root), so that other work on
# the machine (a build, a second test run) does not decide a figure or a ratio; cli.txt's
# realtime_priority says whether it did.
prio=()
if chrt -f 50 true 2>/dev/null; then prio=(chrt -f 50); fi

step "setup (installs only what is missing)"
scripts/setup.sh validate >"$out/setup.log" 2>&1 || { tail -20 "$out/setup.log"; exit 1; }

step "native build (build/native, Release)"
if [ ! -f build/native/build.ninja ]; then
  # the same flags as the README's test command (warnings stay errors for it afterwards)
  cmake -S . -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release -DFIVEBAR_WERROR=ON >"$out/native-build.log" 2>&1
fi
cmake --build build/native --target fivebar_bench fivebar-headless -j"$jobs" >>"$out/native-build.log" 2>&1 ||
  { tail -30 "$out/native-build.log"; exit 1; }

step "Simbody model (build/validation, as scripts/validate.sh)"
if [ ! -f build/validation/build.ninja ]; then
  cmake -S . -B build/validation -G Ninja -DCMAKE_BUILD_TYPE=Release -DFIVEBAR_WERROR=ON -DFIVEBAR_APPS=OFF \
    -DFIVEBAR_TESTS=OFF -DFIVEBAR_BENCH=OFF -DFIVEBAR_VALIDATION=ON >"$out/simbody-build.log" 2>&1 ||
    { tail -30 "$out/simbody-build.log"; exit 1; }
fi
cmake --build build/validation --target fivebar_simbody -j"$jobs" >>"$out/simbody-build.log" 2>&1 ||
  { tail -30 "$out/simbody-build.log"; exit 1; }

step "web build (scripts/build-web.sh, then fivebar_bench.js)"
scripts/build-web.sh >"$out/web-build.log" 2>&1 || { tail -30 "$out/web-build.log"; exit 1; }
# shellcheck disable=SC1091
. "$here/emsdk.env"
cmake --build build/web --target fivebar_bench -j"$jobs" >>"$out/web-build.log" 2>&1 ||
  { tail -30 "$out/web-build.log"; exit 1; }
# A stable copy of the site: other builds may rewrite build/web/site meanwhile (a copy taken
# mid-link pairs a new .wasm with an old .js), so copy only once no file of it changed for 15 s
# and none changed while copying.
newest() { find build/web/site -type f -printf '%T@\n' | sort -n | tail -1 | cut -d. -f1; }
for _ in $(seq 60); do
  before=$(newest)
  if [ $(( $(date +%s) - before )) -lt 15 ]; then sleep 5; continue; fi
  rm -rf "$out/site" && cp -r build/web/site "$out/site"
  [ "$(newest)" = "$before" ] && break
done
t_built=$(date +%s)

echo "before $(uptime | sed 's/.*load average: //')" >"$out/load.txt"
step "native benchmarks"
"${prio[@]}" build/native/fivebar_bench --json "$out/native.json" >"$out/native.txt"
step "wasm benchmarks (node)"
# fivebar_bench.js writes --json into emscripten's in-memory file system: read its table.
"${prio[@]}" $FIVEBAR_NODE build/web/fivebar_bench.js >"$out/wasm.txt"
step "command line end to end: 20 s PI-D at 1 kHz output, vs Simbody"
# best wall time of N whole processes (start to last byte written), in ms
# (bash's own clock: timing with two `date` processes added ~9 ms to every figure; the block
# runs at the real-time priority itself, so the timed command starts with no chrt exec)
best_ms() {
  local n=$1 best=""; shift
  for _ in $(seq "$n"); do
    local t0 t1 us
    t0=${EPOCHREALTIME/[.,]/}; "$@" >/dev/null; t1=${EPOCHREALTIME/[.,]/}
    us=$(( t1 - t0 ))
    if [ -z "$best" ] || [ "$us" -lt "$best" ]; then best=$us; fi
  done
  python3 -c "print($best / 1000.0)"
}
cli_scn=tests/bench/pid_20s_1khz.json
(
  if [ ${#prio[@]} -gt 0 ]; then chrt -f -p 50 $BASHPID >/dev/null; fi
  echo "cli_headless_ms $(best_ms 7 build/native/fivebar-headless simulate --scenario $cli_scn --csv "$out/cli.csv")"
  echo "headless_startup_ms $(best_ms 7 build/native/fivebar-headless lessons)"
  echo "gl_startup_ms $(best_ms 7 build/native/fivebar-headless-gl --help)"
  echo "simbody_ms $(best_ms 3 build/validation/tests/validation/fivebar_simbody --scenario $cli_scn --csv "$out/cli-simbody.csv")"
  echo "csv_rows $(($(wc -l <"$out/cli.csv") - 1))"
  # CPU of one run, both threads (the stepping and the CSV pipeline overlap in wall time)
  TIMEFORMAT='%U %S'
  echo "cli_cpu_ms $( { time build/native/fivebar-headless simulate --scenario $cli_scn --csv "$out/cli.csv" \
      >/dev/null 2>&1; } 2>&1 | awk '{print ($1 + $2) * 1000}')"
  echo "realtime_priority $((${#prio[@]} > 0))"
) >"$out/cli.txt"
step "headless OSMesa render, 1280x800"
build/native/fivebar-headless render --png "$out/render.png" --width 1280 --height 800 --frames 120 \
  >"$out/render.txt"
step "headless Chromium"
"${prio[@]}" node tests/bench/browser_bench.mjs "$out/browser.json" --site "$out/site" --runs 5 >"$out/browser.txt"
echo "after $(uptime | sed 's/.*load average: //')" >>"$out/load.txt"
t_end=$(date +%s)

echo
python3 tests/bench/report.py "$out"
echo "bench: build $((t_built - t_start)) s, measurements $((t_end - t_built)) s"
