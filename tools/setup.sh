#!/usr/bin/env bash
# Installs whatever cagecheck needs that is missing (Debian 12 packages only), then configures
# and builds it in Release. Idempotent: a second run installs nothing and rebuilds only what
# changed. Build directory: $CAGECHECK_BUILD_DIR (default: build/ in the checkout).
#   bash tools/setup.sh main     # what the main job needs: the library and the CLI
#   bash tools/setup.sh          # everything (= test): also the tests, benchmarks, fuzzer, browser
#   bash tools/setup.sh --list main|test   # print the packages a mode needs, install nothing
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

list_only=0
if [ "${1:-}" = "--list" ]; then list_only=1; shift; fi
mode=${1:-test}
case "$mode" in main | test) ;; *) echo "tools/setup.sh: mode is main or test, not '$mode'" >&2; exit 64 ;; esac

build_dir=${CAGECHECK_BUILD_DIR:-build}
packages=(
  cmake make g++ ccache pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libjemalloc-dev
  libpugixml-dev libpng-dev         # SVG drawings and mask images (cagecheck import)
)
if [ "$mode" = test ]; then
  packages+=(
    catch2 librapidcheck-dev          # the test suite
    clang libclang-rt-14-dev          # the fuzzer (libFuzzer) of tools/fuzz.sh
    python3 chromium chromium-driver  # the picture tests and the browser test of `report`
    libompl-dev                       # the RRT-Connect baseline of tools/bench (docs/benchmarks.md)
    dpkg-dev file                     # cpack -G DEB and its test (docs/library.md)
    universal-ctags clang-format      # the function-length and formatting checks (docs/architecture.md)
    pybind11-dev python3-dev python3-pytest python3-numpy  # the Python package and its tests (docs/python.md)
    python3-matplotlib                # the worked example of docs/python.md (its plot)
    python3-distributed               # studies on a Dask cluster (docs/cluster.md)
    python3-fonttools fonts-dejavu-core  # the real shapes' scenes from a font (tools/bench/glyph_scenes.py)
  )
fi
if ((list_only)); then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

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

# The main job builds the library and the CLI only; the test mode turns tests and benchmarks on
# in the same build directory (a later `setup.sh` after `setup.sh main` reconfigures it).
if [ "$mode" = main ]; then with=OFF; else with=ON; fi
cached=$(grep -s '^CAGECHECK_BUILD_TESTS:BOOL=' "$build_dir/CMakeCache.txt" | cut -d= -f2 || true)
if [ ! -f "$build_dir/CMakeCache.txt" ] || { [ "$mode" = test ] && [ "$cached" != ON ]; }; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCAGECHECK_BUILD_TESTS=$with -DCAGECHECK_BUILD_BENCH=$with
fi
# CGAL units need up to ~1.6 GB each to compile: two jobs fit the 2-core, 24 GiB machines.
if [ "$mode" = main ]; then
  cmake --build "$build_dir" -j2 --target cagecheck_cli
else
  cmake --build "$build_dir" -j2
fi
