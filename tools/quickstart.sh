#!/usr/bin/env bash
# Set up, build, and run cagecheck's main job on a bundled scene (the paper's Fig. 10).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/setup.sh
build_dir=${CAGECHECK_BUILD_DIR:-build}
scene=${1:-data/paper/fig10-twenty-robots.yaml}
echo
echo "\$ cagecheck slice $scene --theta 0"
"$build_dir/tools/cagecheck" slice "$scene" --theta 0
