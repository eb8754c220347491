#!/usr/bin/env bash
# Do a family's false closures survive a finer test? Runs the decentralized test on every shrunk
# false closure saved by the study (OUT_DIR/disagreements/FAMILY/false-closure-*.yaml) at 0.1 degree
# and with the min-width rule, and prints how many each still calls closed, naming those it opens
# (docs/crosscheck.md quotes these counts).
#
#   bash tools/study/resample.sh OUT_DIR/disagreements/FAMILY
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cagecheck="${CAGECHECK:-$here/build/tools/cagecheck}"
dir="${1:?usage: resample.sh OUT_DIR/disagreements/FAMILY}"
shopt -s nullglob
scenes=("$dir"/false-closure-*.yaml)
[ ${#scenes[@]} -gt 0 ] || { echo "no false closures in $dir" >&2; exit 1; }
verdict() {  # closed or open; anything else (exit 2, 64, 70) stops the script
  local report status=0
  report="$("$cagecheck" decentral "$@" --json)" || status=$?
  [ "$status" -le 1 ] || { echo "cagecheck decentral $* failed (exit $status)" >&2; exit 1; }
  python3 -c 'import json, sys; print(json.load(sys.stdin)["verdict"])' <<< "$report"
}
for variant in "--dtheta 0.1" "--variant min-width"; do
  closed=0
  opened=()
  for scene in "${scenes[@]}"; do
    # shellcheck disable=SC2086  # the variant is two words on purpose
    answer="$(verdict "$scene" $variant)"  # a failed run ends the script (set -e)
    if [ "$answer" = closed ]; then closed=$((closed + 1)); else opened+=("$(basename "$scene")"); fi
  done
  echo "$variant: ${#scenes[@]} false closures, $closed still closed${opened:+; open: ${opened[*]}}"
done
