#!/usr/bin/env bash
# Verdict snapshot: every verify report of a fixed corpus as JSON without its timing, so two
# builds can be compared byte for byte (`diff -r A B`) before and after a change that must not
# change verdicts (a refactoring, a faster data structure).
#
#   tools/bench/verdict_snapshot.sh [--families LIST] [--no-data] [--max-arcs N] \
#       CAGECHECK OUT_DIR [SCENES_PER_FAMILY]
#
# The corpus: every scene under data/{examples,paper,regression,crosscheck} (unless --no-data),
# and SCENES_PER_FAMILY (default 300) generated scenes (seed 1) of each family in LIST
# (comma-separated; default all seven). The time limit is set far beyond any scene's need so
# that only the deterministic limits (arcs, disc corners) end a run: the snapshot does not
# depend on the machine's speed. --max-arcs lowers the arc limit of the generated scenes (the
# thin family takes about a minute per scene at 4096 arcs, more at the default 16384). Each report is
# OUT_DIR/<corpus>/<scene>.json with its exit code appended as a last line; the "seconds" field
# is left out.
set -euo pipefail
families=ring,star,nonconvex,holed,mixed,obstacles,thin
with_data=1
arcs=()
while [[ ${1:-} == --* ]]; do
  case $1 in
    --families) families=$2; shift 2 ;;
    --no-data) with_data=0; shift ;;
    --max-arcs) arcs=(--max-arcs "$2"); shift 2 ;;
    *) echo "verdict_snapshot.sh: unknown option $1" >&2; exit 64 ;;
  esac
done
bin=$(realpath "$1")
out=$2
per_family=${3:-300}
here=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
scenes=$(mktemp -d)
trap 'rm -rf "$scenes"' EXIT

snapshot() {  # snapshot SCENE_FILE DEST_JSON [VERIFY_OPTION...]
  local scene=$1 dest=$2 rc=0
  shift 2
  "$bin" verify --json --time-limit 1000000 "$@" "$scene" >"$dest.tmp" 2>/dev/null || rc=$?
  grep -v '"seconds":' "$dest.tmp" >"$dest" || true
  echo "exit $rc" >>"$dest"
  rm -f "$dest.tmp"
}

if ((with_data)); then
  for dir in examples paper regression crosscheck; do
    mkdir -p "$out/$dir"
    for f in "$here"/data/$dir/*.yaml "$here"/data/$dir/*.json; do
      [[ -e $f ]] || continue
      snapshot "$f" "$out/$dir/$(basename "${f%.*}").json"
    done
  done
fi
for family in ${families//,/ }; do
  "$bin" generate --family "$family" --seed 1 --count "$per_family" --out "$scenes/$family" >/dev/null
  mkdir -p "$out/$family"
  for f in "$scenes/$family"/*; do
    snapshot "$f" "$out/$family/$(basename "${f%.*}").json" "${arcs[@]}"
  done
done
echo "snapshot of $(find "$out" -name '*.json' | wc -l) reports in $out"
