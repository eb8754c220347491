#!/usr/bin/env bash
# Set up and build (tools/setup.sh), then the whole test suite (docs/testing.md): every ctest
# entry on the Release build; the suite again on an AddressSanitizer + UBSan build
# (tools/sanitize.sh); the scene-reader fuzzer for a bounded minute (tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
started=$SECONDS
phase() { echo; echo "=== $1 ($(( (SECONDS - started) / 60 )) min $(( (SECONDS - started) % 60 )) s so far)"; }
phase "set-up and Release build"
bash tools/setup.sh
build_dir=${CAGECHECK_BUILD_DIR:-build}
phase "test suite (Release)"
ctest --test-dir "$build_dir" --output-on-failure -j2
phase "test suite under AddressSanitizer + UndefinedBehaviorSanitizer"
bash tools/sanitize.sh
phase "fuzzing the scene reader"
bash tools/fuzz.sh
phase "all passed"
