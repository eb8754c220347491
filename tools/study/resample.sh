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
verdict() {  # from the exit code (docs/cli.md): 0 closed, 1 open; anything else stops the script
  local status=0
  "$cagecheck" decentral "$@" > /dev/null || status=$?
  case $status in
    0) echo closed ;;
    1) echo open ;;
    *) echo "cagecheck decentral $* failed (exit $status)" >&2; exit 1 ;;
  esac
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
