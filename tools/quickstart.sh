#!/usr/bin/env bash
# Set up, build, and run cagecheck's main job on a bundled scene (the paper's Fig. 10).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/setup.sh main  # only what the main job needs; tools/test.sh adds the rest
build_dir=${CAGECHECK_BUILD_DIR:-build}
scene=${1:-data/paper/fig10-twenty-robots.yaml}
echo
echo "\$ cagecheck verify $scene"
set +e
"$build_dir/tools/cagecheck" verify "$scene"
code=$?
set -e
# Exit codes 0 caged, 1 escapes, 3 undecided, 4 immobilized are answers; 2 (invalid input) and
# 64 or more (usage, internal error) are failures.
if [ $code -eq 2 ] || [ $code -ge 64 ]; then exit $code; fi
