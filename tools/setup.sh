#!/usr/bin/env bash
# Installs whatever cagecheck needs that is missing (Debian 12 packages only), then configures
# (once) and builds it in Release. Idempotent: a second run installs nothing and rebuilds only
# what changed. Build directory: $CAGECHECK_BUILD_DIR (default: build/ in the checkout).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir=${CAGECHECK_BUILD_DIR:-build}
packages=(
  cmake make g++ ccache
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libjemalloc-dev
  catch2 librapidcheck-dev
  clang libclang-rt-14-dev  # the fuzzer (libFuzzer) of tools/fuzz.sh
  python3 chromium chromium-driver  # the picture tests and the browser test of `report`
  libompl-dev                       # the RRT-Connect baseline of tools/bench (docs/benchmarks.md)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "cagecheck setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
fi
# CGAL units need up to ~1.6 GB each to compile: two jobs fit the 2-core, 24 GiB machines.
cmake --build "$build_dir" -j2
