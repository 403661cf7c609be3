#!/usr/bin/env bash
# Regenerates the README's pictures with the headless renderer (OSMesa, no display):
#   docs/fig3-parallel-singularity.png  the paper's Fig. 3 (inverse mode, det A = 0)
#   docs/fig4-serial-singularity.png    the paper's Fig. 4 (forward mode, det B = 0)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin="$here/build/native/fivebar-headless"
[ -x "$bin" ] || { echo "build the native targets first (scripts/test-all.sh)"; exit 1; }
mkdir -p "$here/docs"
"$bin" render --scenario "$here/tests/scenarios/fig3_parallel_inverse.json" --width 1280 --height 800 \
  --png "$here/docs/fig3-parallel-singularity.png"
"$bin" render --scenario "$here/tests/scenarios/fig4_serial_forward.json" --width 1280 --height 800 \
  --png "$here/docs/fig4-serial-singularity.png"
