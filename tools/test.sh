#!/usr/bin/env bash
# Set up, build, and run the whole test suite through ctest.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/setup.sh
build_dir=${CAGECHECK_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j2
