#!/usr/bin/env bash
# The simulation commands end to end (issue 8): simulate writes a trajectory that
# verify-trajectory reads, frame by frame, with the documented exit codes; bad input names the
# file, line and element and leaves no output file; render draws a frame.
# Usage: sim_cli_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }

# A short decentralized run from the left: frames written, every one a valid scene.
"$cli" simulate "$data/sim/star-object.yaml" --scatter 6 --radius 0.3 --seed 2 --closure decentral \
  --steps 600 --test-every 100 -o "$work/t.traj" > "$work/out.txt" 2> "$work/err.txt" || fail "simulate exit $?: $(cat "$work/err.txt")"
grep -q "wrote 7 frames" "$work/out.txt" || fail "simulate: expected 7 frames: $(cat "$work/out.txt")"
[ "$(grep -c '^---' "$work/t.traj")" = 7 ] || fail "trajectory: expected 7 frame documents"

# "first said closed" is the first frame whose recorded test says closed (issue 19, item 17: the
# summary used the phase change instead and disagreed with the frames).
python3 - "$work/t.traj" "$work/out.txt" <<'PY' || fail "simulate's 'first said closed' disagrees with the frames"
import re, sys
says = [m.group(1) for m in re.finditer(r"^test_says: (\S+)", open(sys.argv[1]).read(), re.M)]
first = next((k for k, v in enumerate(says) if v in ("closed", "caged", "immobilized")), None)
out = open(sys.argv[2]).read()
m = re.search(r"first said closed at frame (\d+)", out)
assert (m is None and first is None and "never said closed" in out) or (m and int(m.group(1)) == first), (first, out)
PY

# verify-trajectory: every frame verified; the exit code says whether closure held (0), was lost
# (1) or never proven (3), and agrees with the JSON.
"$cli" verify-trajectory "$work/t.traj" --jobs 2 --json -o "$work/v.json" 2> "$work/err.txt"
code=$?
case $code in 0 | 1 | 3) ;; *) fail "verify-trajectory exit $code: $(cat "$work/err.txt")" ;; esac
python3 - "$work/v.json" "$code" <<'PY' || fail "verify-trajectory JSON disagrees with its exit code"
import json, sys
j = json.load(open(sys.argv[1])); code = int(sys.argv[2])
assert j["frames"] == 7 and len(j["per_frame"]) == 7
assert all(f["verdict"] in ("caged", "escapes", "undecided", "immobilized") for f in j["per_frame"])
first = j["first_caged_frame"]
assert code == (1 if j["lost_frames"] else (3 if first is None or j["unproven_frames"] else 0))
# The first frame (robots scattered far left) escapes.
assert j["per_frame"][0]["verdict"] == "escapes"
PY
"$cli" verify-trajectory "$work/t.traj" --jobs 1 > "$work/v.txt"
grep -q "^frame  step" "$work/v.txt" || fail "verify-trajectory text: no frame table"

# --continuous: every interval but after the last frame proven, not proven or lost; lost exactly
# where its first frame escapes; the fraction of time proven between 0 and 1.
"$cli" verify-trajectory "$work/t.traj" --jobs 2 --continuous --json -o "$work/c.json" 2> "$work/err.txt"
code=$?
case $code in 0 | 1 | 3) ;; *) fail "verify-trajectory --continuous exit $code: $(cat "$work/err.txt")" ;; esac
python3 - "$work/c.json" <<'PY' || fail "verify-trajectory --continuous JSON"
import json, sys
j = json.load(open(sys.argv[1])); f = j["per_frame"]
assert "interval" not in f[-1]
for k in range(len(f) - 1):
    i = f[k]["interval"]
    assert i["verdict"] in ("caged throughout", "not proven", "lost"), i
    assert (i["verdict"] == "lost") == (f[k]["verdict"] in ("escapes", "invalid")), (k, i)
    assert i["drift_recorded"] and float(i["drift"]["value"]) >= 0
c = j["continuous"]
assert 0 <= c["time_proven"] <= c["time_total"] and abs(c["time_total"] - (f[-1]["time"] - f[0]["time"])) < 1e-9
PY
"$cli" verify-trajectory "$work/t.traj" --jobs 2 --continuous --report "$work/c.html" > "$work/c.txt"
# --report: the page with one mark per frame and one bar per interval (issue 21).
frames=$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["per_frame"]))' "$work/c.json")
[ "$(grep -o '<rect class="frame"' "$work/c.html" | wc -l)" -eq "$frames" ] || fail "verify-trajectory --report: not one mark per frame"
[ "$(grep -o '<rect class="interval"' "$work/c.html" | wc -l)" -eq $((frames - 1)) ] ||
  fail "verify-trajectory --report: not one bar per interval"
grep -q "caged throughout .* of the trajectory" "$work/c.txt" || fail "verify-trajectory --continuous text: no summary"

# A frame drawn.
"$cli" render "$work/t.traj" --frame 3 -o "$work/f3.svg" 2> /dev/null || fail "render --frame"
python3 -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" "$work/f3.svg" || fail "render --frame: not XML"
"$cli" render "$work/t.traj" --frame 99 -o "$work/f99.svg" 2> /dev/null
[ $? = 64 ] || fail "render --frame 99 of 7 frames: expected exit 64"
[ ! -e "$work/f99.svg" ] || fail "render --frame 99: partial output"

# Bad input: a malformed frame names file, line and element (exit 2, no output file).
sed '0,/^phase: approach/s//phase: hovering/' "$work/t.traj" > "$work/bad.traj"
line=$(grep -n '^phase: hovering' "$work/bad.traj" | cut -d: -f1)
"$cli" verify-trajectory "$work/bad.traj" -o "$work/bad.txt" 2> "$work/err.txt"
[ $? = 2 ] || fail "bad phase: expected exit 2"
grep -q "bad.traj:$line:[0-9]*: frame document 1.phase" "$work/err.txt" || fail "bad phase: message $(cat "$work/err.txt")"
[ ! -e "$work/bad.txt" ] || fail "bad phase: partial output"
printf 'format: something-else\nversion: 1\nclosure: exact\ndt: 0.1\n' > "$work/other.traj"
"$cli" verify-trajectory "$work/other.traj" 2> "$work/err.txt"
[ $? = 2 ] && grep -q "other.traj:1:[0-9]*: format" "$work/err.txt" || fail "wrong format: $(cat "$work/err.txt")"
"$cli" simulate "$data/sim/star-object.yaml" --scatter 3 --goal 1,x -o "$work/g.traj" 2> /dev/null
[ $? = 64 ] && [ ! -e "$work/g.traj" ] || fail "--goal 1,x: expected exit 64 and no file"
"$cli" simulate "$data/sim/star-object.yaml" -o "$work/none.traj" 2> "$work/err.txt"
[ $? = 2 ] && grep -q "no robots" "$work/err.txt" && [ ! -e "$work/none.traj" ] || fail "no robots: $(cat "$work/err.txt")"
"$cli" simulate "$data/examples/bar-rotation-bounded.yaml" --steps 10 -o "$work/bar.traj" > /dev/null 2> "$work/err.txt"
code=$?
# The bar is convex, so star-shaped about its centroid: it simulates.
[ $code = 0 ] || fail "bar: exit $code $(cat "$work/err.txt")"

if [ $failed -eq 0 ]; then echo "simulation commands: all passed"; else echo "simulation commands: $failed failed"; exit 1; fi
