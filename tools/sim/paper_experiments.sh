#!/usr/bin/env bash
# The paper's two experiments (Wang & Kumar, section 6, Figs. 10 and 11), simulated and verified
# frame by frame, each with the exact closure test and with the decentralized one driving k_spin.
# Writes the trajectories and verification tables to OUT (default build/sim) and pictures of
# chosen frames to docs/images/ (docs/simulation.md says which).
# Usage: tools/sim/paper_experiments.sh [CAGECHECK] [OUT]   (ONLY="fig11-exact ..." runs those alone)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
cli=${1:-build/tools/cagecheck}
out=${2:-build/sim}
mkdir -p "$out" docs/images
object=data/sim/star-object.yaml

run() {  # name, then simulate options
  local name=$1
  shift
  if [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $name "* ]]; then return; fi
  echo "== $name: cagecheck simulate $object $* -o $out/$name.traj"
  "$cli" simulate "$object" "$@" -o "$out/$name.traj"
  # verify-trajectory exits 1 when closure is lost and 3 when it is not proven: results here.
  "$cli" verify-trajectory "$out/$name.traj" -o "$out/$name.txt" || true
  grep -E "^closure|^the controller" "$out/$name.txt"
}

# Fig. 10: twenty robots from random positions on the left; the paper reports closure during the
# approach, without spinning. Gain 50: with radius-0.15 robots the fields (degree 2 in length at
# k = 1) are otherwise too weak to spread the robots around the object within the run.
fig10="--scatter 20 --radius 0.15 --seed 1 --gain 50 --steps 6000 --test-every 50 --goal 4,0"
run fig10-exact $fig10 --closure exact
run fig10-decentral $fig10 --closure decentral
# Fig. 11: four robots of radius 0.6; the paper reports closure only after searching by spinning,
# then transport. L_sen = 1.5 P_d (robots across the object see and attract each other): they
# settle where the object is trapped only at its current orientation, as in the paper's stage IV.
fig11="--scatter 4 --radius 0.6 --seed 1 --steps 8000 --test-every 20 --goal 4,0 --sensor-range 3.94"
run fig11-exact $fig11 --closure exact
run fig11-decentral $fig11 --closure decentral
# The same with the default L_sen = P_d: the robots spread further and close the cage on approach.
run fig11-near-exact --scatter 4 --radius 0.6 --seed 1 --steps 8000 --test-every 20 --goal 4,0 --closure exact

# Pictures: the frame where closure is first proven, and the last frame, of the exact runs; the
# first frame of the decentralized Fig. 11 run where its test said closed (k_spin off).
frame_of() {  # file, pattern whose 6th word is the frame
  grep -m1 "$2" "$1" | awk '{print $6}'
}
for name in fig10-exact fig11-exact; do
  [ -e "$out/$name.txt" ] || continue
  first=$(frame_of "$out/$name.txt" "^closure first proven at frame")
  last=$(awk '/^ *[0-9]+ +[0-9]+ /{n=$1} END{print n}' "$out/$name.txt")
  [ -n "$first" ] && "$cli" render "$out/$name.traj" --frame "$first" -o "docs/images/sim-$name-first-caged.svg"
  "$cli" render "$out/$name.traj" --frame "$last" -o "docs/images/sim-$name-last.svg"
done
if [ -e "$out/fig11-decentral.txt" ]; then
  first_closed=$(awk '/^ *[0-9]+ +[0-9]+ / && ($4 == "closed" || $4 == "transport") {print $1; exit}' "$out/fig11-decentral.txt")
  [ -n "$first_closed" ] && "$cli" render "$out/fig11-decentral.traj" --frame "$first_closed" -o docs/images/sim-fig11-decentral-first-closed.svg
fi
echo "done: $out"
