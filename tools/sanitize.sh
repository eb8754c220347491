#!/usr/bin/env bash
# Builds the library, CLI and tests with AddressSanitizer + UndefinedBehaviorSanitizer in
# $CAGECHECK_SANITIZE_DIR (default build-sanitize/, at -O1: half the compile time of -O3) and runs
# the ctest suite on that build, all but the entries labelled `slow`, which repeat covered code
# paths on inputs ten times slower under the sanitizers (docs/testing.md). Expects the packages of
# tools/setup.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
dir=${CAGECHECK_SANITIZE_DIR:-build-sanitize}
if [ ! -f "$dir/CMakeCache.txt" ]; then
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DCAGECHECK_SANITIZE=ON -DCAGECHECK_BUILD_BENCH=OFF > /dev/null
fi
cmake --build "$dir" -j2
# Half the property cases, and verify calls in them stopped at 64 arcs: the instrumented build
# is about ten times slower; the Release run does the full counts.
export CAGECHECK_PROPERTY_SCALE=${CAGECHECK_PROPERTY_SCALE:-0.5}
export CAGECHECK_PROPERTY_MAX_ARCS=${CAGECHECK_PROPERTY_MAX_ARCS:-64}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$dir" --output-on-failure -j2 --label-exclude slow
