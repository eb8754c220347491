#!/usr/bin/env bash
# Set up, build, and run cagecheck's main job on a bundled scene (the paper's Fig. 10).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/setup.sh
build_dir=${CAGECHECK_BUILD_DIR:-build}
scene=${1:-data/paper/fig10-twenty-robots.yaml}
echo
echo "\$ cagecheck verify $scene"
# verify exits 0 caged, 1 escapes, 3 undecided, 4 immobilized: all are answers, not failures.
"$build_dir/tools/cagecheck" verify "$scene" || [ $? -ne 2 ] && [ $? -lt 64 ]
