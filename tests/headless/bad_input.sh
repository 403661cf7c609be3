#!/usr/bin/env bash
# Command-line rows of docs/bad-input.md: `fivebar-headless simulate` with bad scenario
# files exits 1 (2 for usage errors), prints the reason on stderr and writes no CSV.
# Usage: tests/headless/bad_input.sh [PATH/TO/fivebar-headless]   (default build/native)
set -uo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$here/build/native/fivebar-headless}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0

# row NAME EXPECTED_EXIT STDERR_SUBSTRING -- simulate ARGS... (the CSV goes to $work/out.csv)
row() {
  local name=$1 want=$2 msg=$3; shift 4
  rm -f "$work/out.csv"
  "$bin" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if [ $rc != "$want" ]; then
    echo "FAIL $name: exit $rc, expected $want"; cat "$work/stderr"; fails=$((fails + 1)); return
  fi
  if ! grep -qF -- "$msg" "$work/stderr"; then
    echo "FAIL $name: stderr lacks '$msg':"; cat "$work/stderr"; fails=$((fails + 1)); return
  fi
  if [ -e "$work/out.csv" ]; then
    echo "FAIL $name: a CSV was written"; fails=$((fails + 1)); return
  fi
  if [ -s "$work/stdout" ] && [ "$want" = 1 ]; then
    echo "FAIL $name: something was written to stdout"; fails=$((fails + 1)); return
  fi
  echo "ok $name"
}
# bad NAME FILE_CONTENT STDERR_SUBSTRING: a scenario file with that content.
bad() {
  printf '%s' "$2" >"$work/$1.json"
  row "$1" 1 "$3" -- simulate --scenario "$work/$1.json" --csv "$work/out.csv"
}

bad malformed '{"design": {"l1": 0.2,, "l2": 0.2}}' "simulate: $work/malformed.json: not valid JSON: "
head -c 300 "$here/tests/scenarios/default.json" >"$work/truncated.json"
row truncated 1 "not valid JSON: " -- simulate --scenario "$work/truncated.json" --csv "$work/out.csv"
python3 -c "import sys; sys.stdout.write('{\"lab\": {\"pad\": \"' + 'x' * (1 << 20) + '\"}}')" >"$work/oversized.json"
row oversized 1 "scenario too large (> 1048576 bytes, 1 MiB)" -- simulate --scenario "$work/oversized.json" --csv "$work/out.csv"
bad type_confused '{"design": {"l1": "0.2"}}' "design.l1: must be a number"
bad not_object '[1, 2]' "(top level): must be an object"
bad zero_length '{"design": {"l1": 0}}' "design.l1: must be a finite number in [0.001, 10] m, got 0"
bad huge_length '{"design": {"l5": 1e9}}' "design.l5: must be a finite number in [0.001, 10] m, got 1e+09"
bad cannot_assemble '{"design": {"l5": 2}}' "design: cannot assemble"
bad zero_mass '{"dynamics": {"mass": [0.5, 0, 0.5, 0.5]}}' "dynamics.mass[1]: must be a finite number in [0.0001, 1000] kg, got 0"
bad negative_friction '{"dynamics": {"friction": {"P": -1}}}' "dynamics.friction.P: must be a finite number in [0, 100]"
bad huge_gain '{"control": {"P": [1e300, 10]}}' "control.P[0]: must be a finite number in [0, 1e+06], got 1e+300"
bad stiff_gain '{"control": {"P": [100000, 10]}}' "too stiff for dt = 0.001 s"
bad huge_force '{"events": [{"t": 0, "force": [1e9, 0]}]}' "events[0].force[0]: must be a finite number in [-1000, 1000] N, got 1e+09"
bad unreachable_setpoint '{"events": [{"t": 0, "setpoint": [3.141592653589793, 0]}]}' "events[0].setpoint: unreachable: |B1B2| = 0.8800 m > l2 + l3 = 0.4000 m"
bad duplicate_key '{"duration": 1, "duration": 2}' 'duplicate key "duration"'
row missing_file 1 "simulate: $work/none.json: cannot open the file" -- simulate --scenario "$work/none.json" --csv "$work/out.csv"
row no_scenario 2 "simulate: give --scenario FILE.json or --lesson ID" -- simulate --csv "$work/out.csv"
row unknown_argument 2 "simulate: unexpected argument '--bogus'" -- simulate --bogus --csv "$work/out.csv"
row until_not_a_time 2 "simulate: --until must be a time in s" -- simulate --scenario "$here/tests/scenarios/default.json" --until soon --csv "$work/out.csv"
row until_off_grid 1 "simulate: --until 0.0005 s is not a multiple of dt" -- simulate --scenario "$here/tests/scenarios/default.json" --until 0.0005 --csv "$work/out.csv"
row until_after_end 1 "simulate: --until 99 s is after the end" -- simulate --scenario "$here/tests/scenarios/default.json" --until 99 --csv "$work/out.csv"

# The 3-RRR's --until / --save and run snapshot (issue 16): the same rules, the same messages.
rrr="$here/tests/scenarios/rrr/pid_wrench.json"
row rrr_until_not_a_time 2 "simulate: --until must be a time in s" -- simulate --scenario "$rrr" --until soon --csv "$work/out.csv"
row rrr_until_off_grid 1 "simulate: --until 0.0005 s is not a multiple of dt = 0.001 s" -- simulate --scenario "$rrr" --until 0.0005 --csv "$work/out.csv"
row rrr_until_after_end 1 "simulate: --until 99 s is after the end (duration = 20 s)" -- simulate --scenario "$rrr" --until 99 --csv "$work/out.csv"
"$bin" simulate --scenario "$rrr" --until 10.003 --save "$work/rrr-mid.json" --csv /dev/null 2>"$work/stderr" \
  || { echo "FAIL rrr save at 10.003 s"; cat "$work/stderr"; fails=$((fails + 1)); }
row rrr_until_before_run 1 "simulate: --until 5 s is before the run's t = 10.003 s" -- simulate --scenario "$work/rrr-mid.json" --until 5 --csv "$work/out.csv"
# rrr_run FILE_NAME PYTHON_EDIT STDERR_SUBSTRING: the saved 3-RRR file with its run edited.
rrr_run() {
  python3 -c "import json, sys; j = json.load(open(sys.argv[1])); r = j['run']; $2; json.dump(j, open(sys.argv[2], 'w'))" \
    "$work/rrr-mid.json" "$work/$1.json"
  row "$1" 1 "$3" -- simulate --scenario "$work/$1.json" --csv "$work/out.csv"
}
rrr_run rrr_run_after_end "r['step'] = 30000; r['t'] = 30.0" "run.step: after the end (duration / dt = 20000)"
rrr_run rrr_run_t_off "r['t'] = 11.0" "run.t: must be step · dt = 10.003 s"
rrr_run rrr_run_cursor "r['next_event'] = 1" "run.next_event: events[1] at t = 10 s is due at or before the run's t = 10.003 s"
rrr_run rrr_run_short_q "r['q'] = r['q'][:4]" "run.q: must be an array of 9 numbers"
rrr_run rrr_run_open_loop "r['q'][6] += 0.01" "simulate: $work/rrr_run_open_loop.json: run: "
rrr_run rrr_run_missing "del r['h_next']" "run.h_next: missing (a run snapshot is written whole)"
rrr_run rrr_run_version1 "j['version'] = 1" 'run: needs "version": 2'

# render's vector figures and frames (issue 17): usage errors exit 2, nothing written.
row svg_panel_unknown 2 "render: --svg-panel must be mechanism, joint or plots (not 'robot')" -- render --svg "$work/out.csv" --svg-panel robot
row svg_theme_unknown 2 "render: --svg-theme must be print or screen (not 'pink')" -- render --svg "$work/out.csv" --svg-theme pink
row svg_panel_without_svg 2 "render: --svg-panel and --svg-theme need --svg OUT.svg" -- render --png "$work/out.csv" --svg-panel joint
row render_no_output 2 "render: --png OUT.png or --svg OUT.svg is required" -- render --lesson fig3-parallel-inverse
row fps_zero 2 "render: --fps must be a frame rate in [1, 120] (not '0')" -- render --lesson fig6-serial-force --frames "$work/frames" --fps 0
row from_not_time 2 "render: --from must be a time in s" -- render --lesson fig6-serial-force --frames "$work/frames" --from soon
row to_before_from 2 "render: --to 1 s is before --from 2 s" -- render --lesson fig6-serial-force --frames "$work/frames" --from 2 --to 1
row video_format 2 "render: --video must end in .mp4 or .webm (not '$work/out.avi')" -- render --lesson fig6-serial-force --video "$work/out.avi"
row frames_and_png 2 "render: give --png / --svg (one picture) or --frames DIR / --video (a run), not both" -- render --frames "$work/frames" --png "$work/out.csv"
row frames_and_time 2 "give the times as --from T0 --to T1, not --time" -- render --frames "$work/frames" --time 3
row range_without_frames 2 "render: --from, --to and --fps need --frames DIR or --video OUT.mp4" -- render --png "$work/out.csv" --fps 10
row too_many_frames 2 "render: 3600001 frames is too many" -- render --lesson fig6-serial-force --frames "$work/frames" --to 30000 --fps 120
row frames_after_end 1 "render: --from 0 / --to 500 s: the run lasts" -- render --lesson fig6-serial-force --frames "$work/frames" --to 500 --fps 1
[ ! -e "$work/frames/frame-00000.png" ] || { echo "FAIL: a bad frames request wrote a frame"; fails=$((fails + 1)); }

# Control: a good scenario does write the CSV (so the checks above can fail).
"$bin" simulate --scenario "$here/tests/scenarios/default.json" --csv "$work/out.csv" 2>"$work/stderr"
if [ $? = 0 ] && [ -s "$work/out.csv" ]; then echo "ok good scenario writes a CSV"
else echo "FAIL good scenario: no CSV"; cat "$work/stderr"; fails=$((fails + 1)); fi

[ $fails = 0 ] && echo "bad input: all rows ok" || echo "bad input: $fails rows FAILED"
[ $fails = 0 ]
