#!/usr/bin/env bash
# Headless checks: the OSMesa render writes a PNG of the requested size that is not blank,
# and the desktop binary opens a GLFW window under Xvfb and draws frames.
# Usage: tests/headless/run.sh OUTDIR   (binaries from build/native)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$here/build/test-logs/headless}
mkdir -p "$out"
bin="$here/build/native"
check="python3 $here/tests/headless/check_png.py"

"$bin/fivebar-headless" render --png "$out/ui-1280x800.png"
$check "$out/ui-1280x800.png" 1280 800 && echo "ok render 1280x800"
"$bin/fivebar-headless" render --png "$out/ui-640x480.png" --width 640 --height 480
$check "$out/ui-640x480.png" 640 480 && echo "ok render 640x480"
if "$bin/fivebar-headless" render --png "$out/bad.png" --width -5 2>/dev/null; then
  echo "FAIL: a negative width was accepted"; exit 1
fi
echo "ok render rejects a bad size"

xvfb-run -a -s "-screen 0 1280x800x24" "$bin/fivebar" --frames 30 | tee "$out/desktop.log"
grep -q "30 frames" "$out/desktop.log" && echo "ok desktop window under Xvfb"
