#!/usr/bin/env bash
# `cagecheck region` end to end (issue 37): the text report and the JSON contract (every class's
# cells merged into polygons whose areas add up to the box's), the scene's robot and box checked
# as usage, the output refused over the input.
# Usage: region_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"
ring="$data/examples/square-ring-of-four.yaml"
args=(--robot 0 --box 3/2,-1,7/2,1 --resolution 1/8 --max-arcs 512)

"$cli" region "$ring" "${args[@]}" > "$work/out" 2> "$work/err"; code=$?
if [ $code -eq 0 ] && grep -q "^robot            robots\[0\] (radius 1, at (5/2, 0) in the file)" "$work/out" &&
   grep -q "^box              \[3/2, 7/2\] x \[-1, 1\]" "$work/out" &&
   grep -q "^outside          without robots\[0\] the object escapes" "$work/out" &&
   grep -q "^  caged          area " "$work/out"; then ok; else bad "region text: exit $code $(cat "$work/out" "$work/err")"; fi

"$cli" region "$ring" "${args[@]}" --json -o "$work/r.json" 2> "$work/err"; code=$?
if [ $code -eq 0 ] && /usr/bin/python3 - "$work/r.json" <<'PY'; then ok; else bad "region --json: exit $code $(cat "$work/err")"; fi
import json, sys
r = json.load(open(sys.argv[1]))["region"]
assert r["robot"] == 0 and r["box"] == [1.5, -1.0, 3.5, 1.0] and r["resolution"] == 0.125
assert r["without"] == "escapes" and r["cells"] > 0
def ring_area(ring):
    return sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(ring, ring[1:] + ring[:1])) / 2
total = 0
for kind in ("caged", "escapes", "overlaps", "undecided"):
    merged = sum(ring_area(p[0]) + sum(ring_area(h) for h in p[1:]) for p in r[kind])
    assert abs(merged - r["area"][kind]) < 1e-9, (kind, merged, r["area"][kind])
    for p in r[kind]:
        assert ring_area(p[0]) > 0 and all(ring_area(h) < 0 for h in p[1:])
    total += r["area"][kind]
assert abs(total - 4.0) < 1e-9, total
assert r["area"]["caged"] > 0 and r["area"]["overlaps"] > 0
PY

# The decentralized map: its areas and polygons in JSON, its panel in the picture.
"$cli" region "$ring" "${args[@]}" --decentral --json -o "$work/d.json" --svg "$work/d.svg" 2> "$work/err"; code=$?
if [ $code -eq 0 ] && /usr/bin/python3 - "$work/d.json" <<'PY' && grep -q 'class="decentral-closed"' "$work/d.svg"; then ok; else bad "region --decentral: exit $code $(cat "$work/err")"; fi
import json, sys
d = json.load(open(sys.argv[1]))["region"]["decentral"]
assert d["variant"] == "sampled" and d["dtheta"] == 1 and d["sampled_at"] == "cell centres"
assert d["closed_area"] > 0 and d["false_closure_area"] <= d["closed_area"]
assert all(k in d for k in ("closed", "false_closure", "missed_closure", "preconditions_met"))
PY

# --jobs: the same report on one worker process or two (the levels' cells anywhere, recorded in
# order), but for the seconds.
"$cli" region "$ring" "${args[@]}" --jobs 1 --json -o "$work/j1.json" 2> /dev/null
"$cli" region "$ring" "${args[@]}" --jobs 2 --json -o "$work/j2.json" 2> /dev/null
if /usr/bin/python3 - "$work/j1.json" "$work/j2.json" <<'PY'; then ok; else bad "region --jobs 1 and 2 differ"; fi
import json, sys
a, b = (json.load(open(p))["region"] for p in sys.argv[1:])
a.pop("seconds"); b.pop("seconds")
assert a == b
PY

# --all: every robot's region; the ring of four is symmetric under a quarter turn, so the four
# regions have the same areas; one picture each.
"$cli" region "$ring" --all --box=-4,-4,4,4 --resolution 1/2 --max-arcs 512 --json -o "$work/all.json" --svg "$work/all.svg" 2> "$work/err"; code=$?
if [ $code -eq 0 ] && ls "$work"/all-{0,1,2,3}.svg > /dev/null 2>&1 && /usr/bin/python3 - "$work/all.json" <<'PY'; then ok; else bad "region --all: exit $code $(cat "$work/err")"; fi
import json, sys
regions = json.load(open(sys.argv[1]))["regions"]
assert [r["robot"] for r in regions] == [0, 1, 2, 3]
assert all(r["area"] == regions[0]["area"] for r in regions), [r["area"] for r in regions]
PY
"$cli" region "$ring" --all --robot 1 > /dev/null 2> "$work/err"; code=$?
if [ $code -eq 64 ] && grep -q "excludes" "$work/err"; then ok; else bad "region --all --robot 1: exit $code"; fi
"$cli" region "$ring" > /dev/null 2> "$work/err"; code=$?
if [ $code -eq 64 ] && grep -q "\-\-robot K or \-\-all" "$work/err"; then ok; else bad "region without --robot: exit $code $(cat "$work/err")"; fi

# The picture: one filled path per class present, robot 0 dashed, the legend's areas.
"$cli" region "$ring" "${args[@]}" --svg "$work/r.svg" > /dev/null 2> "$work/err"; code=$?
if [ $code -eq 0 ] && grep -q 'class="region-caged"' "$work/r.svg" && grep -q 'class="region-overlaps"' "$work/r.svg" &&
   grep -q 'class="region-robot"' "$work/r.svg" && grep -q "caged: every placement cages the object (area" "$work/r.svg" &&
   /usr/bin/python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$work/r.svg"; then ok; else bad "region --svg: exit $code $(cat "$work/err")"; fi

# Usage: a robot the scene lacks, a box without area, a resolution of 0; an output over its input.
for bad_args in "--robot 4" "--robot 0 --box 1,1,1,2" "--robot 0 --box 1,2,3" "--robot 0 --resolution 0"; do
  "$cli" region "$ring" $bad_args -o "$work/none.json" > /dev/null 2> "$work/err"; code=$?
  if [ $code -eq 64 ] && grep -q "^cagecheck region: " "$work/err" && [ ! -e "$work/none.json" ]; then ok; else bad "region $bad_args: exit $code $(cat "$work/err")"; fi
done
cp "$ring" "$work/ring.yaml"
"$cli" region "$work/ring.yaml" --robot 0 -o "$work/ring.yaml" > /dev/null 2> "$work/err"; code=$?
if [ $code -eq 2 ] && cmp -s "$work/ring.yaml" "$ring"; then ok; else bad "region -o over its scene: exit $code"; fi

tally region_end_to_end
