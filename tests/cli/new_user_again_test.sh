#!/usr/bin/env bash
# What a new user hit the second time (issue 36), end to end: progress lines that count what they
# say, a trajectory or witness given where a scene belongs (and the reverse) named as such,
# outputs that would replace an input refused, option and scene messages with the tool's words and
# places, one number format, the exit codes in every --help.
# Usage: new_user_again_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"
expect() {  # expect CODE PATTERN FILE DESCRIPTION
  if [ "$code" -eq "$1" ] && grep -q -- "$2" "$3"; then ok; else bad "$4: exit $code, $(head -c 400 "$3")"; fi
}
two="$data/examples/square-two-robots.yaml"
four="$data/examples/square-four-robots.yaml"
"$cli" simulate "$data/sim/star-object.yaml" --scatter 4 --radius 0.3 --steps 60 --test-every 20 \
  --closure decentral -o "$work/t.traj" > /dev/null 2>&1
"$cli" verify "$two" --witness "$work/w.json" > /dev/null 2>&1

# 7. Progress lines (shown on a terminal: `script` gives the command one): verify-trajectory
# counts frames, and a simulation with a goal, which ends when the object arrives, gives its time
# left as an upper end.
if command -v script > /dev/null; then
  script -qec "$cli verify-trajectory $work/t.traj --jobs 1" /dev/null > "$work/tty" 2>&1
  if grep -q "frames/s" "$work/tty" && ! grep -q "scenes/s" "$work/tty"; then ok; else bad "verify-trajectory progress: $(tr '\r' '\n' < "$work/tty" | tail -3)"; fi
  script -qec "$cli simulate $data/sim/star-object.yaml --scatter 4 --radius 0.3 --steps 40 --test-every 20 --closure decentral --goal 3,0 -o $work/g.traj" /dev/null > "$work/tty" 2>&1
  if grep -q "ETA at most" "$work/tty"; then ok; else bad "simulate --goal progress: $(tr '\r' '\n' < "$work/tty" | tail -3)"; fi
fi

# 8. The wrong kind of file, said so: what it is and what belongs there.
"$cli" verify "$work/t.traj" > /dev/null 2> "$work/err"; code=$?
expect 2 "this is a trajectory (written by cagecheck simulate), not a scene" "$work/err" "verify TRAJECTORY"
"$cli" render "$work/t.traj" -o "$work/x.svg" > /dev/null 2> "$work/err"; code=$?
expect 2 "render --frame K draws its frame K" "$work/err" "render TRAJECTORY without --frame"
"$cli" validate "$two" "$two" > /dev/null 2> "$work/err"; code=$?
expect 2 "this is a scene file, not a witness" "$work/err" "validate SCENE SCENE"
"$cli" verify "$work/w.json" > /dev/null 2> "$work/err"; code=$?
expect 2 "this is an escape witness (written by cagecheck verify --witness), not a scene" "$work/err" "verify WITNESS"
"$cli" verify-trajectory "$work/w.json" > /dev/null 2> "$work/err"; code=$?
expect 2 "not a trajectory" "$work/err" "verify-trajectory WITNESS"
printf '{"format": "cagecheck-witness/1", "poses": [}' > "$work/bad.json"
"$cli" validate "$two" "$work/bad.json" > /dev/null 2> "$work/err"; code=$?
expect 2 "bad.json:1:[0-9]*: not valid JSON" "$work/err" "validate with broken witness JSON"

# 9. An output that is an input is refused and the input kept; a picture into a file of another
# extension is written with a warning.
cp "$four" "$work/s.yaml"
for args in "verify $work/s.yaml -o $work/s.yaml" "render $work/s.yaml -o $work/s.yaml" "verify $work/s.yaml --witness $work/s.yaml" "report $work/s.yaml -o $work/s.yaml" "verify $work/s.yaml -o $work/r.txt --witness $work/r.txt"; do
  $cli $args > /dev/null 2> "$work/err"; code=$?
  if [ $code -eq 2 ] && grep -q "refusing to write the output over the input file\|given for two outputs" "$work/err" && cmp -s "$work/s.yaml" "$four"; then ok; else bad "$args: exit $code $(cat "$work/err")"; fi
done
"$cli" render "$four" -o "$work/x.png" > /dev/null 2> "$work/err"; code=$?
expect 0 "warning: .*x.png: writing SVG into a file whose name does not end in .svg" "$work/err" "render -o x.png"

# 10. Messages: CLI11's with the tool's prefix and the reports' numbers; the nearest name of a
# misspelt value; a decimal comma; a tab; an overlap with its place; an unknown command before
# --help; a time limit of 0.
"$cli" verify "$four" --time-limit -5 > /dev/null 2> "$work/err"; code=$?
expect 64 "^cagecheck verify: --time-limit: must be more than 0 and at most 10000000, found -5" "$work/err" "--time-limit -5"
"$cli" verify "$four" --time-limit 0 > /dev/null 2> "$work/err"; code=$?
expect 64 "must be more than 0" "$work/err" "--time-limit 0"
"$cli" verify > /dev/null 2> "$work/err"; code=$?
expect 64 "^cagecheck verify: scene is required" "$work/err" "verify without a scene"
"$cli" verify "$four" --mode sample > /dev/null 2> "$work/err"; code=$?
expect 64 "did you mean 'sampled'" "$work/err" "--mode sample"
"$cli" batch --generate stars -o "$work/b.jsonl" > /dev/null 2> "$work/err"; code=$?
expect 64 "did you mean 'star'" "$work/err" "--generate stars"
"$cli" design --help > "$work/out" 2> "$work/err"; code=$?
expect 64 "unknown command 'design'" "$work/err" "an unknown command with --help"
printf 'object:\n  vertices: [[0, 0], [1, 0], [0, 1]]\nrobots:\n  - {center: [3, 0], radius: 1,5}\n' > "$work/comma.yaml"
"$cli" check "$work/comma.yaml" > /dev/null 2> "$work/err"; code=$?
expect 2 "comma.yaml:4:32: robots\[0\].5: unknown key '5' (a decimal comma before it?" "$work/err" "radius: 1,5"
printf 'object:\n\tvertices: [[0, 0], [1, 0], [0, 1]]\nrobots: []\n' > "$work/tab.yaml"
"$cli" check "$work/tab.yaml" > /dev/null 2> "$work/err"; code=$?
expect 2 "tab.yaml:2:1: a tab in the indentation: YAML indents with spaces only" "$work/err" "a tab"
printf 'object:\n  vertices: [[0, 0], [1, 0], [0, 1]]\nrobots:\n  - {center: [5, 0], radius: 1}\n  - {center: [0.1, 0.1], radius: 1}\n' > "$work/over.yaml"
for sub in check verify; do
  "$cli" $sub "$work/over.yaml" > /dev/null 2> "$work/err"; code=$?
  expect 2 "over.yaml:5:5: robots\[1\]: overlaps the object at its pose" "$work/err" "$sub: an overlap with its place"
done
"$cli" check "$data/invalid/many-problems.yaml" > /dev/null 2> "$work/err"; code=$?
if [ $code -eq 2 ] && [ "$(grep -c '^error: ' "$work/err")" -eq 5 ] &&
   [ "$(grep -o ':[0-9]*:[0-9]*:' "$work/err" | tr -d ':' | tr '\n' ' ')" = "43 632 75 76 812 " ]; then ok; else bad "check reports every problem in file order: $(cat "$work/err")"; fi

# 11. One number format: no "1.000000", no 10-digit reference, no 17-digit trajectory header.
"$cli" decentral "$four" > "$work/out" 2>&1
if grep -q "sampled every 1 deg" "$work/out"; then ok; else bad "decentral's spacing: $(grep sampled "$work/out")"; fi
"$cli" verify "$data/examples/square-two-robots.yaml" --mode sampled --slices 360 > "$work/out" 2>&1
if grep -q "slices every 1 degrees\|every 1 deg" "$work/out"; then ok; else bad "sampled mode's spacing: $(grep every "$work/out")"; fi
printf 'object:\n  vertices: [[0, 0], [2, 0], [0, 2]]\nrobots:\n  - {center: [5, 0], radius: 1}\n' > "$work/third.yaml"
"$cli" verify "$work/third.yaml" > "$work/out" 2>&1
if grep -q "reference      (2/3, 2/3)" "$work/out"; then ok; else bad "the reference point's exact form: $(grep reference "$work/out")"; fi
if grep -q "standoff: 0.05," "$work/t.traj" && ! grep -q "0000000000" "$work/t.traj"; then ok; else bad "trajectory numbers: $(grep standoff "$work/t.traj")"; fi

# 12. Every --help lists its exit codes, 130 for Ctrl-C among them; verify-trajectory's its 3.
for sub in verify margin energy batch crosscheck simulate verify-trajectory report render; do
  "$cli" $sub --help > "$work/out" 2>&1
  if grep -q "^  130 interrupted" "$work/out"; then ok; else bad "$sub --help lacks exit 130"; fi
done
"$cli" verify-trajectory --help > "$work/out" 2>&1
if grep -q "^  3  closure never proven" "$work/out"; then ok; else bad "verify-trajectory --help lacks exit 3"; fi

tally "new user again"
