#!/usr/bin/env bash
# Verdict snapshot: every verify report of a fixed corpus as JSON without its timing, so two
# builds can be compared byte for byte (`diff -r A B`) before and after a change that must not
# change verdicts (a refactoring, a faster data structure).
#
#   tools/bench/verdict_snapshot.sh CAGECHECK OUT_DIR [SCENES_PER_FAMILY]
#
# The corpus: every scene under data/ that `check` accepts, and SCENES_PER_FAMILY (default 300)
# generated scenes of each generator family (seed 1). The time limit is set far beyond any
# scene's need so that only the deterministic limits (arcs, disc corners) can end a run: the
# snapshot does not depend on the machine's speed. Each report is OUT_DIR/<corpus>/<scene>.json
# with its exit code appended as a last line; the "seconds" field is left out.
set -euo pipefail
bin=$(realpath "$1")
out=$2
per_family=${3:-300}
here=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
scenes=$(mktemp -d)
trap 'rm -rf "$scenes"' EXIT

snapshot() {  # snapshot SCENE_FILE DEST_JSON
  local rc=0
  "$bin" verify --json --time-limit 1000000 "$1" >"$2.tmp" 2>/dev/null || rc=$?
  grep -v '"seconds":' "$2.tmp" >"$2" || true
  echo "exit $rc" >>"$2"
  rm -f "$2.tmp"
}

for dir in examples paper regression crosscheck; do
  mkdir -p "$out/$dir"
  for f in "$here"/data/$dir/*.yaml "$here"/data/$dir/*.json; do
    [[ -e $f ]] || continue
    snapshot "$f" "$out/$dir/$(basename "${f%.*}").json"
  done
done
for family in ring star nonconvex holed mixed obstacles thin; do
  "$bin" generate --family "$family" --seed 1 --count "$per_family" --out "$scenes/$family" >/dev/null
  mkdir -p "$out/$family"
  for f in "$scenes/$family"/*; do
    snapshot "$f" "$out/$family/$(basename "${f%.*}").json"
  done
done
echo "snapshot of $(find "$out" -name '*.json' | wc -l) reports in $out"
