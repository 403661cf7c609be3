#!/usr/bin/env bash
# Headless checks: the OSMesa render writes a PNG of the requested size that is not blank,
# and the desktop binary opens a GLFW window under Xvfb and draws frames.
# Usage: tests/headless/run.sh OUTDIR   (binaries from build/native, or $FIVEBAR_BIN)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$here/build/test-logs/headless}
mkdir -p "$out"
bin="${FIVEBAR_BIN:-$here/build/native}"
check="python3 $here/tests/headless/check_png.py"

"$bin/fivebar-headless" render --png "$out/ui-1280x800.png"
$check "$out/ui-1280x800.png" 1280 800
echo "ok render 1280x800"
"$bin/fivebar-headless" render --png "$out/ui-640x480.png" --width 640 --height 480
$check "$out/ui-640x480.png" 640 480
echo "ok render 640x480"
if "$bin/fivebar-headless" render --png "$out/bad.png" --width -5 2>/dev/null; then
  echo "FAIL: a negative width was accepted"; exit 1
fi
echo "ok render rejects a bad size"

# The paper's Fig. 3 (parallel singularity, inverse mode) and Fig. 4 (serial singularity,
# forward mode): both loci colours in both panels (dark theme: serial red, parallel blue), the
# legends' own sample lines not counted. Fig. 4's parallel locus in the mechanism panel is
# mostly under the open legend: 109 px of it show at 1280×800 (other panels: 550-1040 px).
serial="235,50,45"; parallel="70,150,230"
for fig in fig3_parallel_inverse fig4_serial_forward; do
  "$bin/fivebar-headless" render --scenario "$here/tests/scenarios/$fig.json" --png "$out/$fig.png" \
    --state "$out/$fig.json"
  $check "$out/$fig.png" 1280 800 --state "$out/$fig.json" \
    --colors "$serial:400@mechanism" --colors "$parallel:80@mechanism" \
    --colors "$serial:400@joint" --colors "$parallel:150@joint"
  echo "ok render $fig: serial and parallel loci in both panels"
done
grep -q '"classification":"parallel"' "$out/fig3_parallel_inverse.json" || { echo "FAIL: fig3 is not a parallel singularity"; exit 1; }
echo "ok fig3 is a parallel singularity"
grep -q '"classification":"serial"' "$out/fig4_serial_forward.json" || { echo "FAIL: fig4 is not a serial singularity"; exit 1; }
echo "ok fig4 is a serial singularity"

# Every built-in lesson renders (briefly simulated) and simulates to its end with its check holding.
# The 3-RRR's (rrr-*, issue 16) render at t = 0 (the lab runs no 3-RRR simulation yet) and write
# the 23-column CSV.
lessons=$("$bin/fivebar-headless" lessons | cut -f1)
[ "$(echo "$lessons" | wc -l)" -ge 12 ] || { echo "FAIL: fewer than 12 lessons"; exit 1; }
[ "$(echo "$lessons" | grep -c '^rrr-')" -eq 4 ] || { echo "FAIL: not 4 3-RRR lessons"; exit 1; }
rrr_header='t,theta1,theta2,theta3,theta1_d,theta2_d,theta3_d,omega1,omega2,omega3,x,y,phi,tau1,tau2,tau3,fx,fy,mz,detA,detB,energy,constraint_error'
for id in $lessons; do
  case "$id" in
    rrr-*) when=(); header="^$rrr_header\$" ;;
    *) when=(--time 0.5); header='^t,theta1,theta2,' ;;
  esac
  "$bin/fivebar-headless" render --lesson "$id" --png "$out/lesson-$id.png" "${when[@]}" --width 640 --height 400 >/dev/null
  $check "$out/lesson-$id.png" 640 400 >/dev/null
  "$bin/fivebar-headless" simulate --lesson "$id" --csv "$out/lesson-$id.csv" 2>"$out/lesson-$id.check"
  head -1 "$out/lesson-$id.csv" | grep -q "$header" || { echo "FAIL: $id CSV header"; exit 1; }
  grep -q "^lesson $id: holds: .* ✓$" "$out/lesson-$id.check" || { echo "FAIL: $id: $(cat "$out/lesson-$id.check")"; exit 1; }
done
echo "ok $(echo "$lessons" | wc -l) lessons render and simulate, every check holds at the end"
if "$bin/fivebar-headless" render --lesson no-such-lesson --png "$out/bad.png" 2>/dev/null; then
  echo "FAIL: an unknown lesson was accepted"; exit 1
fi

# Frames of a run (issue 17): numbered PNGs of the whole UI, byte-identical run to run; the
# video through ffmpeg has one frame per PNG at the asked rate; without ffmpeg, a clear message.
frames_args=(render --lesson fig6-serial-force --from 59 --to 61 --fps 5 --width 640 --height 400)
rm -rf "$out/frames-a" "$out/frames-b"
"$bin/fivebar-headless" "${frames_args[@]}" --frames "$out/frames-a" | tee "$out/frames.log"
"$bin/fivebar-headless" "${frames_args[@]}" --frames "$out/frames-b" >/dev/null
n=$(find "$out/frames-a" -name 'frame-*.png' | wc -l)
[ "$n" = 11 ] || { echo "FAIL: $n frames for 2 s at 5 fps, expected 11"; exit 1; }
[ -f "$out/frames-a/frame-00000.png" ] && [ -f "$out/frames-a/frame-00010.png" ] || { echo "FAIL: frame names"; exit 1; }
(cd "$out/frames-a" && sha256sum frame-*.png) >"$out/frames-a.sha"
(cd "$out/frames-b" && sha256sum frame-*.png) >"$out/frames-b.sha"
cmp -s "$out/frames-a.sha" "$out/frames-b.sha" || { echo "FAIL: two runs gave different frames"; exit 1; }
[ "$(cut -d' ' -f1 "$out/frames-a.sha" | sort -u | wc -l)" -ge 2 ] || { echo "FAIL: the frames do not change over the run"; exit 1; }
$check "$out/frames-a/frame-00005.png" 640 400 >/dev/null
echo "ok frames: 11 PNG frames, byte-identical in two runs"
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
  for ext in mp4 webm; do
    "$bin/fivebar-headless" "${frames_args[@]}" --video "$out/fig6.$ext" | tee -a "$out/frames.log"
    got=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,r_frame_rate,width,height \
          -of default=noprint_wrappers=1 "$out/fig6.$ext" | tr '\n' ' ')
    echo "$got" | grep -q "nb_read_frames=11" && echo "$got" | grep -q "r_frame_rate=5/1" \
      && echo "$got" | grep -q "width=640" || { echo "FAIL: $ext video: $got"; exit 1; }
    echo "ok video $ext: $got"
  done
else
  echo "FAIL: ffmpeg is not installed (scripts/setup.sh installs it for the tests)"; exit 1
fi
if env PATH=/nonexistent "$bin/fivebar-headless" "${frames_args[@]}" --video "$out/none.mp4" 2>"$out/noffmpeg.err"; then
  echo "FAIL: --video without ffmpeg succeeded"; exit 1
fi
grep -q "apt-get install ffmpeg" "$out/noffmpeg.err" || { echo "FAIL: no install hint: $(cat "$out/noffmpeg.err")"; exit 1; }
[ ! -e "$out/none.mp4" ] || { echo "FAIL: a video was written without ffmpeg"; exit 1; }
echo "ok --video without ffmpeg says how to install it"

xvfb-run -a -s "-screen 0 1280x800x24" "$bin/fivebar" --frames 30 | tee "$out/desktop.log"
grep -q "30 frames" "$out/desktop.log" || { echo "FAIL: the desktop window did not draw 30 frames"; exit 1; }
echo "ok desktop window under Xvfb"

# Save at T and continue: the rows are byte-identical to the uninterrupted run's (issue 11).
python3 "$here/tests/headless/check_continuation.py" "$bin/fivebar-headless" "$here/tests/scenarios" "$out/continuation"
