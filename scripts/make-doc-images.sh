#!/usr/bin/env bash
# Regenerates the README's pictures with the headless renderer (OSMesa, no display):
#   docs/fig3-parallel-singularity.png  the paper's Fig. 3 (inverse mode, det A = 0)
#   docs/fig4-serial-singularity.png    the paper's Fig. 4 (forward mode, det B = 0)
#   docs/rrr-slices.png, docs/rrr-slices-L0.2.png  the 3-RRR: workspace at φ and joint slice at θ3
#                                       with their ellipses, at L = circumradius and L = 0.2 m
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin="$here/build/native/fivebar-headless"
[ -x "$bin" ] || { echo "build the native targets first (scripts/test-all.sh)"; exit 1; }
mkdir -p "$here/docs"
"$bin" render --scenario "$here/tests/scenarios/fig3_parallel_inverse.json" --width 1280 --height 800 \
  --png "$here/docs/fig3-parallel-singularity.png"
"$bin" render --scenario "$here/tests/scenarios/fig4_serial_forward.json" --width 1280 --height 800 \
  --png "$here/docs/fig4-serial-singularity.png"
# The 3-RRR (issue 15): both slices with their ellipses, at L = the platform's circumradius and
# at L = 0.2 m (the Jacobian tab beside it: the singular values move, det A does not).
"$bin" render --scenario "$here/tests/scenarios/rrr/slices_picture.json" --width 1280 --height 800 \
  --png "$here/docs/rrr-slices.png"
"$bin" render --scenario "$here/tests/scenarios/rrr/slices_picture_L.json" --width 1280 --height 800 \
  --png "$here/docs/rrr-slices-L0.2.png"
