#!/usr/bin/env bash
# Headless renders of the 3-RRR (issue 15): every scenario of tests/scenarios/rrr renders
# through the one scenario parser, is not blank, and draws the robot (its joints, yellow) and
# the singularity curves (serial red, parallel blue) in the mechanism panel (those of the
# workspace at the current φ that the state counts) and the joint panel (the slice at θ3);
# the state JSON says "robot": "3-RRR" with finite numbers only. Every check exits non-zero when it fails.
# Usage: tests/headless/rrr.sh [BINDIR] [OUTDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin="${1:-${FIVEBAR_BIN:-$here/build/native}}/fivebar-headless"
out="${2:-$(mktemp -d)}"
mkdir -p "$out"
check="python3 $here/tests/headless/check_png.py"
serial="235,50,45"; parallel="70,150,230"; joint="240,200,70"
for f in "$here"/tests/scenarios/rrr/*.json; do
  name=$(basename "$f" .json)
  "$bin" render --scenario "$f" --png "$out/rrr-$name.png" --state "$out/rrr-$name.json" >/dev/null
  # A workspace slice at some φ holds no curve of a kind (skewed_fk: no parallel one), so the
  # mechanism panel must show each kind the state says its slice has (the legends' own sample
  # lines do not count: check_png.py).
  curves=()
  for kind in serial parallel; do
    n=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['rrr']['slices']['workspace_$kind'])" "$out/rrr-$name.json")
    if [ "$n" -gt 0 ]; then
      if [ $kind = serial ]; then curves+=(--colors "$serial:20@mechanism"); else curves+=(--colors "$parallel:20@mechanism"); fi
    fi
  done
  $check "$out/rrr-$name.png" 1280 800 --state "$out/rrr-$name.json" \
    --colors "$joint:40@mechanism" "${curves[@]}" \
    --colors "$serial:100@joint" --colors "$parallel:100@joint" \
    || { echo "FAIL: $name: blank, or robot / curves not drawn"; exit 1; }
  python3 - "$out/rrr-$name.json" <<'PY' || { echo "FAIL: $name: state"; exit 1; }
import json, math, sys
text = open(sys.argv[1]).read()
assert "NaN" not in text and "Infinity" not in text, "non-finite number in the state"
j = json.loads(text)
assert j["robot"] == "3-RRR", j["robot"]
r = j["rrr"]
assert r["fk_count"] >= 1 and r["ik_count"] >= 1, (r["fk_count"], r["ik_count"])
assert r["slices"]["workspace_serial"] > 0 and r["slices"]["joint_parallel"] > 0, r["slices"]
def finite(v):
    if isinstance(v, dict): return all(finite(x) for x in v.values())
    if isinstance(v, list): return all(finite(x) for x in v)
    return v is None or isinstance(v, (str, bool)) or math.isfinite(v)
assert finite(r), "non-finite in rrr"
PY
  echo "ok render 3-RRR $name: robot, serial and parallel curves in both panels, finite state"
done
# The Jacobian tab of the 3-RRR at a phone's size renders too.
echo '{"robot": "3-RRR", "wrench": [2, -1, 0.05], "lab": {"tab": "Jacobian"}}' > "$out/rrr-jacobian.json"
"$bin" render --scenario "$out/rrr-jacobian.json" --png "$out/rrr-jacobian-390x844.png" --width 390 --height 844 >/dev/null
$check "$out/rrr-jacobian-390x844.png" 390 844
echo "ok render 3-RRR Jacobian tab 390x844"
