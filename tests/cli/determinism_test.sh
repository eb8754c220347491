#!/usr/bin/env bash
# Determinism (issue 5): the same input gives byte-identical JSON, timing fields aside, across
# runs and across --jobs values.
# Usage: determinism_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
untimed() { sed -E 's/"(decentral_)?seconds": ?[0-9.e+-]+,?//g' "$1"; }
same() {  # same LABEL FILE1 FILE2
  if [ -s "$2" ] && cmp -s <(untimed "$2") <(untimed "$3"); then echo "ok: $1"; else echo "FAIL: $1 differs"; failed=$((failed + 1)); fi
}
for scene in "$data/paper/fig11-four-robots-searching.yaml" "$data/examples/bar-rotation-bounded.yaml" \
             "$data/examples/bar-must-rotate-to-escape.yaml" "$data/crosscheck/missed-closure-holed-seed1-21.yaml"; do
  for run in 1 2; do
    "$cli" verify "$scene" --json -o "$work/verify$run.json" --witness "$work/witness$run.json" 2> /dev/null
    "$cli" slice "$scene" --theta 33 --json -o "$work/slice$run.json"
    "$cli" decentral "$scene" --json -o "$work/decentral$run.json"
  done
  same "verify $scene" "$work/verify1.json" "$work/verify2.json"
  [ -f "$work/witness1.json" ] && same "witness $scene" "$work/witness1.json" "$work/witness2.json"
  same "slice $scene" "$work/slice1.json" "$work/slice2.json"
  same "decentral $scene" "$work/decentral1.json" "$work/decentral2.json"
  rm -f "$work"/*.json
done
# One verify, margin and energy on several processes (--jobs): the same report and witness as on one.
for scene in "$data/paper/fig10-twenty-robots.yaml" "$data/regression/keyhole-plate.yaml"; do
  for jobs in 1 2; do
    "$cli" verify "$scene" --jobs $jobs --json -o "$work/verify$jobs.json" --witness "$work/witness$jobs.json" 2> /dev/null
  done
  same "verify --jobs 1 vs 2 $scene" "$work/verify1.json" "$work/verify2.json"
  [ -f "$work/witness1.json" ] && same "witness --jobs 1 vs 2 $scene" "$work/witness1.json" "$work/witness2.json"
  rm -f "$work"/*.json
done
for jobs in 1 2; do
  "$cli" margin "$data/examples/square-ring-of-four.yaml" --jobs $jobs --json -o "$work/margin$jobs.json"
  "$cli" energy "$data/regression/keyhole-plate.yaml" --jobs $jobs --json -o "$work/energy$jobs.json"
done
same "margin --jobs 1 vs 2" "$work/margin1.json" "$work/margin2.json"
same "energy --jobs 1 vs 2" "$work/energy1.json" "$work/energy2.json"
"$cli" verify "$data/paper/fig10-twenty-robots.yaml" --jobs 0 > /dev/null 2>&1
[ $? -eq 64 ] || { echo "FAIL: verify --jobs 0 is not a usage error (64)"; failed=$((failed + 1)); }
# A batch: the same JSON lines whatever the number of workers (lines come in finishing order,
# so they are compared sorted, without their times; the summary is the last line either way).
for jobs in 1 2 3; do
  "$cli" crosscheck --generate all --seed 11 --count 8 --jobs $jobs --json > "$work/cross$jobs.jsonl" 2> /dev/null
  untimed "$work/cross$jobs.jsonl" | sort > "$work/sorted$jobs.jsonl"  # untimed first: times would order lines
done
same "crosscheck --jobs 1 vs 2" "$work/sorted1.jsonl" "$work/sorted2.jsonl"
same "crosscheck --jobs 1 vs 3" "$work/sorted1.jsonl" "$work/sorted3.jsonl"
[ "$(wc -l < "$work/cross1.jsonl")" -eq 9 ] || { echo "FAIL: crosscheck gave $(wc -l < "$work/cross1.jsonl") lines, expected 9"; failed=$((failed + 1)); }
[ $failed -eq 0 ]
