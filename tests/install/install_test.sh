#!/usr/bin/env bash
# The installed library as its users meet it (docs/library.md): `cmake --install` into a fresh
# prefix, then tests/install/consumer built against that prefix alone, by find_package (and refused for
# a version it does not satisfy) and by pkg-config, and run on bundled scenes.
#   tests/install/install_test.sh BUILD_DIR DATA_DIR
set -uo pipefail
build=$1
data=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../support/tally.sh"
prefix=$work/prefix

if cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1; then ok; else bad "cmake --install"; cat "$work/install.log"; fi
for f in include/cagecheck/cagecheck.hpp include/cagecheck/closure/verify.hpp lib/libcagecheck.a \
         lib/cmake/cagecheck/cagecheckConfig.cmake lib/cmake/cagecheck/cagecheckConfigVersion.cmake \
         lib/pkgconfig/cagecheck.pc bin/cagecheck; do
  if [ -f "$prefix/$f" ]; then ok; else bad "not installed: $f"; fi
done
# Nothing of the library's internals is installed (they include CGAL).
if find "$prefix/include" -name '*.hpp' -exec grep -l 'CGAL/' {} + | grep -q .; then bad "an installed header includes CGAL"; else ok; fi

run_consumer() {  # run_consumer BINARY LABEL
  local out rc
  out=$("$1" "$data/examples/square-four-touching.yaml"); rc=$?
  if [ "$rc" -eq 0 ] && [ "$out" = caged ]; then ok; else bad "$2: square-four-touching gave '$out' (exit $rc)"; fi
  out=$("$1" "$data/examples/square-two-robots.yaml"); rc=$?
  if [ "$rc" -eq 1 ] && [ "$out" = "escapes
witness valid" ]; then ok; else bad "$2: square-two-robots gave '$out' (exit $rc)"; fi
}

# find_package(cagecheck 0.1 CONFIG), from the installed tree only.
if cmake -S "$here/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
     -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" 2>&1 &&
   cmake --build "$work/consumer" -j2 >"$work/build.log" 2>&1; then
  ok
  run_consumer "$work/consumer/consumer" "find_package"
else
  bad "the consumer project does not configure or build against the installed tree"
  cat "$work/configure.log" "$work/build.log"
fi
# The version file: 0.1 is this version's minor series; 0.2 and 1.0 are not satisfied by it.
for wanted in 0.2 1.0; do
  if cmake -S "$here/consumer" -B "$work/consumer-$wanted" -DCAGECHECK_WANTED_VERSION=$wanted \
       -DCMAKE_PREFIX_PATH="$prefix" >"$work/v.log" 2>&1; then
    bad "find_package(cagecheck $wanted) accepted the installed version"
  elif grep -q 'compatible with requested version "'"$wanted"'"' "$work/v.log"; then ok
  else bad "find_package(cagecheck $wanted) failed for another reason"; cat "$work/v.log"; fi
done

# pkg-config: the flags alone build the same program.
if cflags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs cagecheck) &&
   c++ -std=c++20 -O1 "$here/consumer/consumer.cpp" $cflags -o "$work/pc-consumer" 2>"$work/pc.log"; then
  ok
  run_consumer "$work/pc-consumer" "pkg-config"
else
  bad "the consumer does not build with pkg-config's flags"; cat "$work/pc.log"
fi
# The Python package, when the build has it (docs/python.md): installed beside the library for
# Debian's python3, importable from the prefix alone, verifying a bundled scene.
if ls "$build"/python/cagecheck/_core*.so >/dev/null 2>&1; then
  site=$(ls -d "$prefix"/lib/python3*/dist-packages 2>/dev/null | head -1)
  if [ -n "$site" ] && [ -f "$site/cagecheck/__init__.py" ] && ls "$site"/cagecheck/_core*.so >/dev/null 2>&1; then ok
  else bad "the Python package is not installed under $prefix/lib/python3*/dist-packages"; fi
  out=$(cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c 'import sys, cagecheck; print(cagecheck.__file__.startswith(sys.argv[1]), cagecheck.verify(sys.argv[2]).verdict.value)' "$prefix" "$data/examples/square-two-robots.yaml" 2>&1)
  if [ "$out" = "True escapes" ]; then ok; else bad "the installed Python package: $out"; fi
fi
tally install_test
