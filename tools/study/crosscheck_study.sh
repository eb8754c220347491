#!/usr/bin/env bash
# The cross-check study of docs/crosscheck.md: 10,000 generated scenes per family (seed 1), in
# chunks of 1,000 so that the study can stop and resume (a chunk whose JSON lines end in a
# complete summary is kept; an unfinished one is run again from its start). Limits are
# machine-independent (an arc limit; the time limit only guards against hangs), so the same
# chunks give the same verdicts on any machine.
#
#   bash tools/study/crosscheck_study.sh OUT_DIR [FAMILY...]
#
# To stop at the next chunk boundary (keeping every finished chunk), create OUT_DIR/stop; the
# next run removes it and resumes.
#
# Writes OUT_DIR/FAMILY-FIRST.jsonl (one line per scene, then a summary) and saves every
# disagreement, shrunk, in OUT_DIR/disagreements/FAMILY/. Needs the build (tools/setup.sh).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cagecheck="${CAGECHECK:-$here/build/tools/cagecheck}"  # CAGECHECK=... runs another build
out="${1:?usage: crosscheck_study.sh OUT_DIR [FAMILY...]}"
shift
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(ring nonconvex holed star mixed obstacles)
per_family=${PER_FAMILY:-10000}
chunk=${CHUNK:-1000}
mkdir -p "$out"
rm -f "$out/stop"
for family in "${families[@]}"; do
  for ((first = 0; first < per_family; first += chunk)); do
    file="$out/$family-$first.jsonl"
    if [ -f "$file" ] && tail -n 1 "$file" | grep -q "\"finished\":$chunk,"; then continue; fi
    if [ -e "$out/stop" ]; then
      echo "$(date -u +%FT%TZ) stopped before $family scenes $first.. ($out/stop)" >&2
      exit 0
    fi
    echo "$(date -u +%FT%TZ) $family scenes $first..$((first + chunk - 1))" >&2
    "$cagecheck" crosscheck --generate "$family" --seed 1 --first "$first" --count "$chunk" --jobs "${JOBS:-2}" \
      --max-arcs 1024 --time-limit 300 --json --save-disagreements "$out/disagreements/$family" \
      > "$file.part"
    mv "$file.part" "$file"
  done
done
