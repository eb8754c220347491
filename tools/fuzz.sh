#!/usr/bin/env bash
# Builds the scene-reader fuzzer (clang, libFuzzer, AddressSanitizer + UBSan; leaks are reported
# too) and runs it for FUZZ_SECONDS (default 60) on a seed corpus made from every scene in data/.
# Exit status non-zero when it finds a crash, hang, leak or unclean error; the input that did it
# is left in $FUZZ_DIR (default build-fuzz/) as crash-*, leak-*, timeout-* or oom-*.
#   bash tools/fuzz.sh            # as CI runs it
#   FUZZ_SECONDS=3600 bash tools/fuzz.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
dir=${FUZZ_DIR:-build-fuzz}
if [ ! -f "$dir/CMakeCache.txt" ]; then
  cmake -S tests/fuzz -B "$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None > /dev/null
fi
cmake --build "$dir" -j2
corpus="$dir/corpus"
mkdir -p "$corpus"
find data -name '*.yaml' -o -name '*.json' | while read -r f; do cp "$f" "$corpus/$(echo "$f" | tr / _)"; done
cd "$dir"
# -timeout: one input taking longer than 10 s is a hang; -rss_limit_mb: no input may need 2 GB.
./scene_parser_fuzz corpus -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 2>&1 | tail -n 25
