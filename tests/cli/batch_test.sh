#!/usr/bin/env bash
# `cagecheck batch` end to end: the lines are the same whatever --jobs (but for the seconds
# taken), in the run's order; --shard I/N covers the run exactly once over I; --resume keeps the
# finished lines, drops a line cut off by a killed run and verifies only what is missing; usage
# errors exit 64 and write nothing.
# Usage: batch_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"
untimed() { sed 's/"seconds":[0-9.e+-]*//' "$1"; }
indices() { /usr/bin/python3 -c 'import json, sys; print(" ".join(str(json.loads(l)["index"]) for l in open(sys.argv[1])), end=" ")' "$1"; }
common=(--bounds-tolerance 1 --max-arcs 64)  # the lines' verdicts do not matter here: fast

# Scene files, two workers against one.
scenes=("$data"/examples/*.yaml)
n=${#scenes[@]}
"$cli" batch "${scenes[@]}" "${common[@]}" --jobs 2 -o "$work/two.jsonl" > "$work/out.txt" 2>&1; code=$?
"$cli" batch "${scenes[@]}" "${common[@]}" --jobs 1 -o "$work/one.jsonl" > /dev/null 2>&1
if [ $code -eq 0 ] && [ "$(wc -l < "$work/two.jsonl")" -eq "$n" ] &&
   diff <(untimed "$work/two.jsonl") <(untimed "$work/one.jsonl") > /dev/null; then ok; else bad "batch --jobs 2 vs 1: exit $code $(cat "$work/out.txt")"; fi
if [ "$(indices "$work/two.jsonl")" = "$(seq 0 $((n - 1)) | tr '\n' ' ')" ]; then ok; else bad "batch order: $(indices "$work/two.jsonl")"; fi
if grep -q "^batch: $n scenes verified: " "$work/out.txt" && head -1 "$work/two.jsonl" | grep -q "\"scene\":\"${scenes[0]}\""; then ok; else bad "batch summary or scene field: $(cat "$work/out.txt")"; fi

# Generated scenes in two shards: every scene once, each line as in the whole run.
"$cli" batch --generate all --seed 3 --count 9 "${common[@]}" --jobs 2 -o "$work/gen.jsonl" > /dev/null 2>&1
"$cli" batch --generate all --seed 3 --count 9 "${common[@]}" --shard 0/2 -o "$work/s0.jsonl" > /dev/null 2>&1
"$cli" batch --generate all --seed 3 --count 9 "${common[@]}" --shard 1/2 -o "$work/s1.jsonl" > /dev/null 2>&1
if [ "$(indices "$work/s0.jsonl")" = "0 2 4 6 8 " ] && [ "$(indices "$work/s1.jsonl")" = "1 3 5 7 " ] &&
   diff <(cat "$work/s0.jsonl" "$work/s1.jsonl" | untimed /dev/stdin | sort) <(untimed "$work/gen.jsonl" | sort) > /dev/null; then ok; else bad "batch --shard: $(indices "$work/s0.jsonl") / $(indices "$work/s1.jsonl")"; fi
if head -1 "$work/gen.jsonl" | grep -q '"generator":{"family":"[a-z-]*","index":0,"seed":3}'; then ok; else bad "batch generator field: $(head -c 300 "$work/gen.jsonl")"; fi

# Resume: three finished lines and a fourth cut off mid-line, as a killed run leaves them.
head -3 "$work/gen.jsonl" > "$work/resumed.jsonl"
sed -n 4p "$work/gen.jsonl" | head -c 40 >> "$work/resumed.jsonl"
"$cli" batch --generate all --seed 3 --count 9 "${common[@]}" --resume "$work/resumed.jsonl" -o "$work/resumed.jsonl" > "$work/out.txt" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q "^batch: 6 scenes verified" "$work/out.txt" &&
   diff <(untimed "$work/resumed.jsonl") <(untimed "$work/gen.jsonl") > /dev/null; then ok; else bad "batch --resume: exit $code $(cat "$work/out.txt")"; fi
# Resuming a finished run verifies nothing and changes nothing.
cp "$work/gen.jsonl" "$work/done.jsonl"
"$cli" batch --generate all --seed 3 --count 9 "${common[@]}" --resume "$work/done.jsonl" -o "$work/done.jsonl" > "$work/out.txt" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q "^batch: 0 scenes verified" "$work/out.txt" && cmp -s "$work/done.jsonl" "$work/gen.jsonl"; then ok; else bad "batch --resume of a finished run: exit $code $(cat "$work/out.txt")"; fi

# Ctrl-C while scenes are in flight: exit 130 (or 0 if it was done first), the lines so far a
# prefix of the whole run's, and --resume completes it as one run would. (Scenes slow enough,
# about 1.7 s for the run, that the interrupt finds some in flight.)
slower=(--bounds-tolerance 1 --max-arcs 512)
"$cli" batch --generate holed --seed 3 --count 12 "${slower[@]}" --jobs 2 -o "$work/holed.jsonl" > /dev/null 2>&1
timeout --preserve-status -s INT 0.7 "$cli" batch --generate holed --seed 3 --count 12 "${slower[@]}" --jobs 2 -o "$work/cut.jsonl" > /dev/null 2>&1; code=$?
got=$(wc -l < "$work/cut.jsonl")
if { [ $code -eq 130 ] || [ $code -eq 0 ]; } &&
   diff <(untimed "$work/cut.jsonl") <(untimed "$work/holed.jsonl" | head -n "$got") > /dev/null; then ok; else bad "batch interrupted: exit $code, $got lines"; fi
"$cli" batch --generate holed --seed 3 --count 12 "${slower[@]}" --jobs 2 --resume "$work/cut.jsonl" -o "$work/cut.jsonl" > /dev/null 2>&1; code=$?
if [ $code -eq 0 ] && diff <(untimed "$work/cut.jsonl") <(untimed "$work/holed.jsonl") > /dev/null; then ok; else bad "batch resumed after Ctrl-C: exit $code"; fi

# A list of scene files (relative to the list's folder); a malformed scene gets an error line.
mkdir -p "$work/list"
cp "$data/examples/square-four-robots.yaml" "$work/list/a.yaml"
cp "$data/invalid/missing-key.yaml" "$work/list/b.yaml"
printf '# two scenes\na.yaml\n\nb.yaml\n' > "$work/list/scenes.txt"
"$cli" batch --list "$work/list/scenes.txt" "${common[@]}" -o "$work/list.jsonl" > /dev/null 2>&1; code=$?
if [ $code -eq 0 ] && sed -n 1p "$work/list.jsonl" | grep -q '"verdict"' &&
   sed -n 2p "$work/list.jsonl" | grep -q '"error":".*b.yaml:[0-9]*:[0-9]*'; then ok; else bad "batch --list: exit $code $(cat "$work/list.jsonl")"; fi

# Usage errors: exit 64, no output file.
for args in "--shard 2/2" "--shard x" "--bounds-tolerance 2" "--threshold -1"; do
  "$cli" batch "${scenes[0]}" $args -o "$work/bad.jsonl" > /dev/null 2>&1; code=$?
  if [ $code -eq 64 ] && [ ! -e "$work/bad.jsonl" ]; then ok; else bad "batch $args: exit $code"; fi
  rm -f "$work/bad.jsonl"
done
"$cli" batch "${scenes[0]}" --generate star -o "$work/bad.jsonl" > /dev/null 2>&1; code=$?
if [ $code -eq 64 ] && [ ! -e "$work/bad.jsonl" ]; then ok; else bad "batch with files and --generate: exit $code"; fi
"$cli" batch "${scenes[0]}" > /dev/null 2>&1; code=$?
if [ $code -eq 64 ]; then ok; else bad "batch without -o: exit $code"; fi
"$cli" batch --list "$work/no-such-list.txt" -o "$work/bad.jsonl" > "$work/err.txt" 2>&1; code=$?
if [ $code -eq 2 ] && grep -q "no-such-list.txt" "$work/err.txt" && [ ! -e "$work/bad.jsonl" ]; then ok; else bad "batch with a missing list: exit $code $(cat "$work/err.txt")"; fi

tally batch_end_to_end
