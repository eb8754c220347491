#!/usr/bin/env bash
# Batch throughput (issue 7): the same generated scenes through `crosscheck` on 1 and on 2
# workers; prints a Markdown section for docs/benchmarks.md (run_benchmarks.sh calls it).
# Usage: tools/bench/batch_bench.sh BUILD_DIR [--quick]
set -euo pipefail
build_dir=$1
shift
count=40
[ "${1:-}" = "--quick" ] && count=10
# Three runs of each, alternating, and the median wall time: single runs on this kind of machine
# vary by up to 30% (the CPU's own speed varies: user time varies as much as wall time).
seconds() {
  local start end
  start=$(date +%s.%N)
  "$build_dir/tools/cagecheck" crosscheck --generate star --seed 1 --count "$count" --jobs "$1" --max-arcs 1024 \
    --time-limit 300 > /dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'
}
ones=() twos=()
for _ in 1 2 3; do
  ones+=("$(seconds 1)")
  twos+=("$(seconds 2)")
done
median() { printf '%s\n' "$@" | sort -n | sed -n 2p; }
one=$(median "${ones[@]}")
two=$(median "${twos[@]}")
echo "### Batch throughput"
echo
echo "\`cagecheck crosscheck --generate star --seed 1 --count $count --max-arcs 1024\` (decentralized test and"
echo "certified verify per scene; the next scene goes to the first free worker), wall-clock seconds of the"
echo "whole run, median of three (runs: 1 worker ${ones[*]}; 2 workers ${twos[*]}):"
echo
echo "| workers | seconds | scenes per second |"
echo "|---|---|---|"
awk -v n="$count" -v t="$one" 'BEGIN { printf "| 1 | %.2f | %.2f |\n", t, n / t }'
awk -v n="$count" -v t="$two" 'BEGIN { printf "| 2 | %.2f | %.2f |\n", t, n / t }'
echo
awk -v a="$one" -v b="$two" 'BEGIN { printf "Speed-up on 2 cores: %.2fx (target: at least 1.8x).\n", a / b }'
echo
