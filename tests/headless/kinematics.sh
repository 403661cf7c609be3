#!/usr/bin/env bash
# The fk / ik commands for both robots (issue 15, "Contracts"): one JSON object on stdout,
# FK∘IK = id through the command line, angles in (−π, π], exit 1 with a message on bad input
# and 2 on a bad command line. Every check exits non-zero when it fails.
# Usage: tests/headless/kinematics.sh [BINDIR]   (default build/native)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin="${1:-${FIVEBAR_BIN:-$here/build/native}}/fivebar-headless"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scen="$here/tests/scenarios"

# check FILE.json PYTHON-EXPRESSION-ON-j MESSAGE
check() {
  python3 - "$1" "$2" "$3" <<'PY' || { echo "FAIL: $3"; exit 1; }
import json, math, sys
j = json.load(open(sys.argv[1]))
ok = eval(sys.argv[2], {"j": j, "math": math, "all": all, "any": any, "len": len, "abs": abs})
sys.exit(0 if ok else 1)
PY
  echo "ok $3"
}

# --- 3-RRR ---
"$bin" ik --scenario "$scen/rrr/default_ik.json" > "$tmp/ik.json"
check "$tmp/ik.json" 'j["robot"] == "3-RRR" and len(j["solutions"]) == 8' "3-RRR ik: 8 branches inside the workspace"
check "$tmp/ik.json" 'all(-math.pi < t <= math.pi for s in j["solutions"] for t in s["theta"])' "3-RRR ik: angles in (-pi, pi]"
check "$tmp/ik.json" 'all(set(s) == {"working", "theta", "detA", "detB"} and len(s["working"]) == 3 for s in j["solutions"])' "3-RRR ik: keys of the contract"
check "$tmp/ik.json" 'len({tuple(s["working"]) for s in j["solutions"]}) == 8' "3-RRR ik: the 8 working-mode triples are distinct"
for f in default_fk skewed_fk; do
  "$bin" fk --scenario "$scen/rrr/$f.json" > "$tmp/$f.json"
  check "$tmp/$f.json" 'j["robot"] == "3-RRR" and 1 <= len(j["solutions"]) <= 6' "3-RRR fk $f: 1 to 6 assembly modes"
  check "$tmp/$f.json" 'all(len(s["pose"]) == 3 and -math.pi < s["pose"][2] <= math.pi for s in j["solutions"])' "3-RRR fk $f: pose [x, y, phi], phi in (-pi, pi]"
  check "$tmp/$f.json" 'all(set(s) == {"pose", "working", "detA", "detB"} for s in j["solutions"])' "3-RRR fk $f: keys of the contract"
  # FK∘IK = id: ik at every FK pose, in its working modes, gives back the inputs.
  theta=$(python3 -c "import json,sys; print(json.dumps(json.load(open('$scen/rrr/$f.json'))['initial']['theta']))")
  design=$(python3 -c "import json,sys; print(json.dumps(json.load(open('$scen/rrr/$f.json')).get('design', {})))")
  n=$(python3 -c "import json; print(len(json.load(open('$tmp/$f.json'))['solutions']))")
  for ((k = 0; k < n; ++k)); do
    python3 - "$tmp/$f.json" "$k" "$design" > "$tmp/back.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["solutions"][int(sys.argv[2])]
w = [c if c != "0" else "+" for c in s["working"]]
print(json.dumps({"robot": "3-RRR", "design": json.loads(sys.argv[3]), "initial": {"pose": s["pose"], "working": w}}))
PY
    "$bin" ik --scenario "$tmp/back.json" > "$tmp/back-ik.json"
    check "$tmp/back-ik.json" "any(all(abs(math.remainder(a - b, 2 * math.pi)) < 1e-9 for a, b in zip(s['theta'], $theta)) for s in j['solutions'])" "3-RRR fk $f: solution $k maps back to theta through ik"
  done
done

# --- five-bar: the existing scenario files, and "robot": "five-bar" explicitly ---
"$bin" fk --scenario "$scen/default.json" > "$tmp/fb-fk.json"
check "$tmp/fb-fk.json" 'j["robot"] == "five-bar" and len(j["solutions"]) == 2' "five-bar fk: two assembly modes"
check "$tmp/fb-fk.json" 'sorted(s["assembly"] for s in j["solutions"]) == ["+", "-"] and all(len(s["pose"]) == 2 and len(s["working"]) == 2 for s in j["solutions"])' "five-bar fk: pose [x, y], assembly + and -, two working modes"
check "$tmp/fb-fk.json" 'all(s["detA"] * (1 if s["assembly"] == "+" else -1) > 0 for s in j["solutions"])' "five-bar fk: sign of det A follows the assembly mode"
python3 -c "
import json; s = json.load(open('$tmp/fb-fk.json'))['solutions'][0]
print(json.dumps({'robot': 'five-bar', 'initial': {'P': s['pose'], 'working': s['working']}}))" > "$tmp/fb-ik-in.json"
"$bin" ik --scenario "$tmp/fb-ik-in.json" > "$tmp/fb-ik.json"
check "$tmp/fb-ik.json" 'j["robot"] == "five-bar" and len(j["solutions"]) == 4' "five-bar ik (robot key given): four branches"
check "$tmp/fb-ik.json" 'any(abs(s["theta"][0] - 1.2) < 1e-9 and abs(s["theta"][1] - 2.0) < 1e-9 for s in j["solutions"])' "five-bar: fk then ik gives back theta = (1.2, 2.0)"
check "$tmp/fb-ik.json" 'all(-math.pi < t <= math.pi for s in j["solutions"] for t in s["theta"])' "five-bar ik: angles in (-pi, pi]"

# --- bad input: exit 1 with a message naming the problem; bad command line: exit 2 ---
expect() {  # expect CODE PATTERN ARGS...
  local code=$1 pattern=$2; shift 2
  set +e
  "$bin" "$@" > "$tmp/out" 2> "$tmp/err"
  local rc=$?
  set -e
  [ "$rc" -eq "$code" ] || { echo "FAIL: '$*' exited $rc, expected $code: $(cat "$tmp/err")"; exit 1; }
  grep -q -- "$pattern" "$tmp/err" || { echo "FAIL: '$*': message lacks '$pattern': $(cat "$tmp/err")"; exit 1; }
  [ ! -s "$tmp/out" ] || { echo "FAIL: '$*' printed on stdout"; exit 1; }
  echo "ok exit $code: $pattern"
}
bad() { printf '%s' "$1" > "$tmp/bad.json"; }
bad '{"robot": "3-RRR", "design": {"l1": [0.14, -1, 0.14]}}';           expect 1 'design.l1\[1\]: must be a finite number' fk --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "design": {"l1": [0.01,0.01,0.01], "l2": [0.01,0.01,0.01]}}'; expect 1 'design: nothing assembles' ik --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "initial": {"pose": [1, 0, 0], "working": ["+","+","+"]}}'; expect 1 'initial.pose: unreachable: leg' ik --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "initial": {"theta": [0, 0, 0]}}';                 expect 1 'initial.theta: cannot be assembled: no assembly mode: |B1B2|' fk --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "colour": 1}';                                  expect 1 'colour: unknown key' fk --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "robot": "3-RRR"}';                             expect 1 'duplicate key "robot"' fk --scenario "$tmp/bad.json"
bad '{"robot": "delta"}';                                               expect 1 'robot: must be "five-bar" or "3-RRR"' fk --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "initial": {"pose": [0,0,0], "working": ["+","x","+"]}}'; expect 1 'initial.working\[1\]' ik --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "initial": {"pose": [0,0,0], "working": ["+","+","+"]}}'; expect 1 'initial.theta: missing' fk --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "design": {"base": [[0,0],[1,0]]}}';             expect 1 'design.base: must be an array of 3 points' fk --scenario "$tmp/bad.json"
bad '{"design": {"l5": 5}}';                                            expect 1 'design' fk --scenario "$tmp/bad.json"
bad '{"robot": "3-RRR", "initial": ';                                   expect 1 'not valid JSON' fk --scenario "$tmp/bad.json"
expect 1 'cannot open' fk --scenario "$tmp/no-such-file.json"
expect 1 'initial.P: missing' ik --scenario "$scen/default.json"
expect 2 'is required' fk
expect 2 "unexpected argument '--frobnicate'" ik --scenario "$scen/default.json" --frobnicate
echo "ok kinematics commands"
