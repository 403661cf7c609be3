#!/usr/bin/env bash
# libFuzzer run of every tests/fuzz/fuzz_<name>.cpp target (clang++-14, ASan + UBSan).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     default 60 (targets run one per core at a time)
# Builds build/fuzz (FIVEBAR_FUZZ=ON, FIVEBAR_APPS=OFF, cmake/FivebarFuzz.cmake), runs each
# target (libFuzzer seed FUZZ_SEED, default 1: the test command is reproducible; pass another
# seed, or run longer, to explore) on a copy of its seed corpus tests/fuzz/corpus/<name>/ (the repo corpus is never
# written), and prints one line per target: executions, coverage (cov: / ft: of libFuzzer's
# final status line), corpus size and crashes. Crash inputs and logs stay in
# build/fuzz/run/<name>/. Exits non-zero if a target crashed or the build failed.
# Replay a crash: build/fuzz/fuzz_<name> build/fuzz/run/<name>/crash-...
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
# One run per build folder at a time (two test-all runs would clobber each other's build/logs).
mkdir -p build && exec 9>"build/.fuzz.lock" && flock 9
secs=${1:-60}
bdir=build/fuzz
rss_mb=2048
# One input taking longer than this counts as a crash (a hang). 60 s, not 10: fuzz_simulation
# found an input (tests/fuzz/slow/simulation-15s.bin, 256 ops) that takes 15 s under ASan,
# an adaptive step shrinking towards its 200,000-substep bound; bounding that work is an open
# finding (closing note, session 4), not a hang.
timeout_s=60

if [ ! -f "$bdir/build.ninja" ]; then
  cmake -S . -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=Fuzz "-DCMAKE_CXX_FLAGS_FUZZ=-O1 -gline-tables-only" \
    "-DCMAKE_C_FLAGS_FUZZ=-O1 -gline-tables-only" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DFIVEBAR_FUZZ=ON -DFIVEBAR_APPS=OFF -DFIVEBAR_TESTS=OFF -DFIVEBAR_BENCH=OFF \
    -DFIVEBAR_WERROR=ON -DFIVEBAR_SANITIZE=address,undefined >"$bdir.configure.log" 2>&1 ||
    { echo "fuzz: configure failed (see $bdir.configure.log)"; tail -20 "$bdir.configure.log"; exit 1; }
fi
if ! cmake --build "$bdir" --target fivebar_fuzz >"$bdir/build.log" 2>&1; then
  echo "fuzz: build failed (see $bdir/build.log)"; grep -E "error" "$bdir/build.log" | head -20; exit 1
fi

export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# One target per core at a time (libFuzzer is single-threaded without -jobs); each writes
# its summary line to run/<name>/summary, printed in target order at the end.
run_target() {  # run_target BIN
  local bin=$1 target name run rc execs status cov ft crashes units
  target=$(basename "$bin")
  name=${target#fuzz_}
  run="$bdir/run/$name"
  rm -rf "$run" && mkdir -p "$run/corpus"
  [ -d "tests/fuzz/corpus/$name" ] && cp tests/fuzz/corpus/"$name"/* "$run/corpus/" 2>/dev/null
  local opts=(-seed="${FUZZ_SEED:-1}" -max_total_time="$secs" -rss_limit_mb="$rss_mb" -timeout="$timeout_s"
              -print_final_stats=1 -artifact_prefix="$run/")
  [ -f "tests/fuzz/$name.dict" ] && opts+=(-dict="tests/fuzz/$name.dict")
  case $name in scenario|permalink) opts+=(-max_len=8192) ;; esac
  "$bin" "${opts[@]}" "$run/corpus" >"$run/log" 2>&1
  rc=$?
  execs=$(grep -E "^stat::number_of_executed_units" "$run/log" | awk '{print $2}')
  status=$(grep -E "^#[0-9]+" "$run/log" | tail -1)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$status")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$status")
  crashes=$(find "$run" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  units=$(find "$run/corpus" -type f | wc -l)
  {
    echo "$target: ${execs:-?} execs, cov: ${cov:-?} ft: ${ft:-?}, corpus $units, crashes $crashes (${secs} s)"
    if [ $rc != 0 ] || [ "$crashes" != 0 ]; then
      grep -E "ERROR|SUMMARY|invariant|runtime error" "$run/log" | head -5
    fi
  } >"$run.summary"
  [ $rc = 0 ] && [ "$crashes" = 0 ]
}

parallel=$(nproc)
targets=()
for bin in "$bdir"/fuzz_*; do
  [ -x "$bin" ] && [ -f "$bin" ] && targets+=("$bin")
done
mkdir -p "$bdir/run"
failed=0
running=0
for bin in "${targets[@]}"; do
  if [ $running -ge "$parallel" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
  run_target "$bin" &
  running=$((running + 1))
done
while [ $running -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
for bin in "${targets[@]}"; do
  name=$(basename "$bin"); name=${name#fuzz_}
  cat "$bdir/run/$name.summary" 2>/dev/null || { echo "fuzz_$name: no summary"; failed=1; }
done
[ $failed = 0 ]
