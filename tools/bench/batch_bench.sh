#!/usr/bin/env bash
# Batch throughput (issue 7): the same generated scenes through `crosscheck` on 1 and on 2
# workers; prints a Markdown section for docs/benchmarks.md (run_benchmarks.sh calls it).
# Usage: tools/bench/batch_bench.sh BUILD_DIR [--quick]
#
# Besides wall time it splits what two workers lose into the two causes that can be measured
# from the runs' own per-scene times: scenes running slower beside each other (the sum of their
# times, 2 workers against 1) and the hand-out order (the makespan a perfect machine would reach
# with those per-scene times, handing the next scene to the first free worker as crosscheck does).
set -euo pipefail
build_dir=$1
shift
count=200
[ "${1:-}" = "--quick" ] && count=10
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Three runs of each, alternating, and the median wall time: single runs on this kind of machine
# vary by up to 30% (the CPU's own speed varies: user time varies as much as wall time).
run() {  # run JOBS REPEAT: writes $work/JOBS-REPEAT.jsonl and .wall
  local start end
  start=$(date +%s.%N)
  "$build_dir/tools/cagecheck" crosscheck --generate star --seed 1 --count "$count" --jobs "$1" --max-arcs 1024 \
    --time-limit 300 --json > "$work/$1-$2.jsonl"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }' > "$work/$1-$2.wall"
}
for r in 1 2 3; do
  run 1 "$r"
  run 2 "$r"
done
python3 - "$work" "$count" <<'EOF'
import json, sys, statistics
work, count = sys.argv[1], int(sys.argv[2])
def load(jobs, r):
    wall = float(open(f"{work}/{jobs}-{r}.wall").read())
    times = {}
    for line in open(f"{work}/{jobs}-{r}.jsonl"):
        d = json.loads(line)
        if "index" in d:
            times[d["index"]] = d["seconds"] + d["decentral_seconds"]
    return wall, [times[i] for i in sorted(times)]
runs = {j: [load(j, r) for r in (1, 2, 3)] for j in (1, 2)}
def median_run(j):  # the run with the median wall time
    return sorted(runs[j], key=lambda w: w[0])[1]
one_wall, one_times = median_run(1)
two_wall, two_times = median_run(2)
def makespan(times, workers=2):  # next scene, in index order, to the first free worker
    free = [0.0] * workers
    for t in times:
        k = free.index(min(free))
        free[k] += t
    return max(free)
sum1, sum2 = sum(one_times), sum(two_times)
ideal = makespan(two_times)
walls = lambda j: " ".join(f"{w:.2f}" for w, _ in runs[j])
print("### Batch throughput\n")
print(f"`cagecheck crosscheck --generate star --seed 1 --count {count} --max-arcs 1024` (decentralized test and")
print("certified verify per scene; the next scene goes to the first free worker), wall-clock seconds of the")
print(f"whole run, median of three (runs: 1 worker {walls(1)}; 2 workers {walls(2)}):\n")
print("| workers | seconds | scenes per second |")
print("|---|---|---|")
print(f"| 1 | {one_wall:.2f} | {count / one_wall:.2f} |")
print(f"| 2 | {two_wall:.2f} | {count / two_wall:.2f} |")
print(f"\nSpeed-up on 2 cores: {one_wall / two_wall:.2f}x (target: at least 1.8x).\n")
idle = 1 - (sum2 / 2) / ideal if ideal > 0 else 0
print("Where two workers lose, from the median runs' per-scene times (decentralized test and verify):")
print("summed, the scenes took")
print(f"{sum1:.2f} s on one worker and {sum2:.2f} s on two (each ran {sum2 / sum1:.2f}x as long beside another);")
print(f"handed out in order to the first free worker, those times need at least {ideal:.2f} s on two")
print(f"workers (half their sum is {sum2 / 2:.2f} s, the longest scene {max(two_times):.2f} s: {100 * idle:.0f}% of the workers'")
print(f"time idle at the end); the remaining {max(0.0, two_wall - ideal):.2f} s of the two-worker run is starting")
print("workers, generating and parsing scenes and collecting results.\n")
EOF
