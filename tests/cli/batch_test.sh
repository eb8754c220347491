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
if grep -q "^batch: $n scenes in $work/two.jsonl (0 kept, $n new): " "$work/out.txt" && head -1 "$work/two.jsonl" | grep -q "\"scene\":\"${scenes[0]}\""; then ok; else bad "batch summary or scene field: $(cat "$work/out.txt")"; fi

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
if [ $code -eq 0 ] && grep -q "^batch: 9 scenes in $work/resumed.jsonl (3 kept, 6 new)" "$work/out.txt" &&
   diff <(untimed "$work/resumed.jsonl") <(untimed "$work/gen.jsonl") > /dev/null; then ok; else bad "batch --resume: exit $code $(cat "$work/out.txt")"; fi
# Resuming a finished run verifies nothing and changes nothing.
cp "$work/gen.jsonl" "$work/done.jsonl"
"$cli" batch --generate all --seed 3 --count 9 "${common[@]}" --resume "$work/done.jsonl" -o "$work/done.jsonl" > "$work/out.txt" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q "^batch: 9 scenes in $work/done.jsonl (9 kept, 0 new)" "$work/out.txt" && cmp -s "$work/done.jsonl" "$work/gen.jsonl"; then ok; else bad "batch --resume of a finished run: exit $code $(cat "$work/out.txt")"; fi

# Resuming from another run's file is refused before anything is written (issue 36, item 1):
# other scenes (a generated run's lines given to a run over files), other options (a 32-arc limit
# against the 64 the lines were verified with), another seed.
refused() {  # refused NAME EXPECTED-WORDS ARGS...: exit 2, the words, no output file
  local name=$1 words=$2; shift 2
  rm -f "$work/other.jsonl"
  "$cli" batch "$@" --resume "$work/gen.jsonl" -o "$work/other.jsonl" > "$work/out.txt" 2> "$work/err.txt"; local code=$?
  if [ $code -eq 2 ] && grep -q "gen.jsonl:[0-9]*: cannot resume from this file: .*$words" "$work/err.txt" &&
     [ ! -e "$work/other.jsonl" ]; then ok; else bad "batch --resume from $name: exit $code $(cat "$work/err.txt" "$work/out.txt")"; fi
}
refused "a generated run, for files" "is the generator .* in this run the file" "${scenes[@]}" "${common[@]}"
refused "other options" "verified with max_arcs 64, this run uses 32" --generate all --seed 3 --count 9 --bounds-tolerance 1 --max-arcs 32
refused "another seed" "seed 3, index 0, in this run the generator .* seed 4" --generate all --seed 4 --count 9 "${common[@]}"
refused "another shard" "scene 1 .* is not one of this run's scenes" --generate all --seed 3 --count 9 "${common[@]}" --shard 0/2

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

# Ctrl-C with one worker stops within a second too (it once waited for the running verify's time
# limit), exits 130, and the summary counts what the file holds (issue 36, items 4 and 5). The
# scene takes far longer than the second allowed (50 s when measured): fig. 11's object with its
# robots moved off their places by about 0.063, as margin's search moves them, a cage within a
# thousandth of opening that needs thousands of arcs.
cat > "$work/slow.yaml" <<'SLOW'
version: 1
name: "fig. 11 with its robots moved about 0.063 by margin's search"
object:
  vertices: [[0.995, 0.1], [0.503, 0.362], [0.411, 0.912], [-0.062, 0.617], [-0.584, 0.812], [-0.565, 0.255], [-0.995, -0.1], [-0.503, -0.362], [-0.411, -0.912], [0.062, -0.617], [0.584, -0.812], [0.565, -0.255]]
  reference: [0, 0]
robots:
  - {center: [1.885, 0.238], radius: 0.6}
  - {center: [-0.2080930312, 1.9408877552], radius: 0.6}
  - {center: [-1.9282453342, -0.1918261451], radius: 0.6}
  - {center: [0.2793323151, -1.9324843009], radius: 0.6}
SLOW
for jobs in 1 2; do
  start=$(date +%s%N)
  timeout --preserve-status -s INT 1 "$cli" batch "$data/examples/square-four-robots.yaml" "$work/slow.yaml" "$work/slow.yaml" \
    --time-limit 60 --jobs $jobs -o "$work/int.jsonl" > "$work/out.txt" 2> "$work/err.txt"; code=$?
  took=$(( ($(date +%s%N) - start) / 1000000 ))  # ms
  held=$(wc -l < "$work/int.jsonl")
  if [ $code -eq 130 ] && [ "$took" -lt 3000 ] && [ "$held" -ge 1 ] &&
     grep -q "^batch: $held scenes\? in $work/int.jsonl (0 kept, $held new)" "$work/out.txt" &&
     grep -q "interrupted: $held of 3 new scenes written" "$work/err.txt"; then ok; else bad "batch --jobs $jobs interrupted: exit $code after $took ms, $held lines: $(cat "$work/out.txt" "$work/err.txt")"; fi
done
timeout --preserve-status -s INT 1 "$cli" crosscheck "$work/slow.yaml" --jobs 1 --time-limit 60 > "$work/out.txt" 2> "$work/err.txt"; code=$?
if [ $code -eq 130 ] && grep -q "interrupted: 0 of 1 scenes finished" "$work/err.txt"; then ok; else bad "crosscheck --jobs 1 interrupted: exit $code $(cat "$work/err.txt")"; fi
# One scene: verify stops at once, exit 130, no output file and no temporary file left.
timeout --preserve-status -s INT 1 "$cli" verify "$work/slow.yaml" --time-limit 60 -o "$work/slow.txt" > /dev/null 2> "$work/err.txt"; code=$?
if [ $code -eq 130 ] && grep -q "interrupted" "$work/err.txt" && [ ! -e "$work/slow.txt" ] &&
   [ -z "$(ls -A "$work" | grep '^\.slow')" ]; then ok; else bad "verify interrupted: exit $code $(cat "$work/err.txt")"; fi

# An output that is an input is refused, and the input is left as it was (issue 36, item 9).
cp "$data/examples/square-four-robots.yaml" "$work/keep.yaml"
"$cli" batch "$work/keep.yaml" -o "$work/keep.yaml" > /dev/null 2> "$work/err.txt"; code=$?
if [ $code -eq 2 ] && grep -q "refusing to write the output over the input file" "$work/err.txt" &&
   cmp -s "$work/keep.yaml" "$data/examples/square-four-robots.yaml"; then ok; else bad "batch -o over its scene: exit $code $(cat "$work/err.txt")"; fi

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
if [ $code -eq 2 ] && grep -q "no-such-list.txt: cannot read the scene list: No such file or directory" "$work/err.txt" && [ ! -e "$work/bad.jsonl" ]; then ok; else bad "batch with a missing list: exit $code $(cat "$work/err.txt")"; fi

tally batch_end_to_end
