#!/usr/bin/env bash
# The Debian package (docs/library.md): `cpack -G DEB` in the build directory, then the package
# installed by dpkg into a fresh root whose package database is empty, its `cagecheck verify`
# run there on bundled scenes, and every shared library that binary loads checked to come from a
# package the .deb depends on (so apt, installing it on a clean Debian 12, brings them all).
#   tests/install/package_test.sh BUILD_DIR DATA_DIR
set -uo pipefail
build=$1
data=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../support/tally.sh"

if (cd "$build" && cpack -G DEB -B "$work/pkg") >"$work/cpack.log" 2>&1; then ok; else bad "cpack -G DEB"; cat "$work/cpack.log"; fi
deb=$(ls "$work"/pkg/cagecheck_*.deb 2>/dev/null | head -1)
if [ -n "$deb" ]; then ok; else bad "no cagecheck_*.deb written"; tally package_test; exit 1; fi
field() { dpkg-deb -f "$deb" "$1"; }
if [ "$(field Package)" = cagecheck ]; then ok; else bad "Package: $(field Package)"; fi
version=$(sed -n 's/^project(cagecheck VERSION \([0-9.]*\).*/\1/p' "$here/../../CMakeLists.txt")
if [ "$(field Version)" = "$version" ]; then ok; else bad "Version $(field Version), project() says $version"; fi
depends=$(field Depends)

# A fresh root: dpkg's database empty, so nothing is "installed" there but this package
# (--force-depends: its dependencies are the host's, checked below against Depends).
root=$work/root
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
touch "$root/var/lib/dpkg/status"
if dpkg --root="$root" --force-depends --force-not-root --log=/dev/null -i "$deb" >"$work/dpkg.log" 2>&1; then ok
else bad "dpkg -i into a fresh root"; cat "$work/dpkg.log"; fi
for f in usr/bin/cagecheck usr/include/cagecheck/cagecheck.hpp usr/lib/cmake/cagecheck/cagecheckConfig.cmake \
         usr/lib/pkgconfig/cagecheck.pc; do
  if [ -e "$root/$f" ]; then ok; else bad "the package does not install /$f"; fi
done
if ls "$build"/python/cagecheck/_core*.so >/dev/null 2>&1; then
  # The Python package where Debian's python3 looks, importable from the installed root.
  site=$root/usr/lib/python3/dist-packages
  if [ -f "$site/cagecheck/__init__.py" ]; then ok; else bad "the package does not install the Python package in /usr/lib/python3/dist-packages"; fi
  out=$(cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c 'import sys, cagecheck; print(cagecheck.verify(sys.argv[1]).verdict.value)' "$data/examples/square-two-robots.yaml" 2>&1)
  if [ "$out" = escapes ]; then ok; else bad "the packaged Python package: $out"; fi
fi
if dpkg --root="$root" -s cagecheck 2>/dev/null | grep -q '^Status: install ok installed'; then ok
else bad "dpkg does not list cagecheck as installed"; fi

cli=$root/usr/bin/cagecheck
out=$("$cli" verify "$data/examples/square-four-touching.yaml"); rc=$?
if [ "$rc" -eq 0 ] && grep -q 'verdict *caged' <<<"$out"; then ok; else bad "installed verify on square-four-touching: exit $rc"; echo "$out"; fi
out=$("$cli" verify --witness "$work/w.json" "$data/examples/square-two-robots.yaml"); rc=$?
if [ "$rc" -eq 1 ] && "$cli" validate "$data/examples/square-two-robots.yaml" "$work/w.json" >/dev/null; then ok
else bad "installed verify/validate on square-two-robots: exit $rc"; fi
if [ "$("$cli" --version | grep -o '[0-9][0-9.]*' | head -1)" = "$version" ]; then ok; else bad "installed --version"; fi

# Every shared library the installed binary loads belongs to a package named in Depends.
while read -r lib; do
  pkg=$(dpkg -S "$lib" 2>/dev/null | head -1 | cut -d: -f1)
  [ -z "$pkg" ] && pkg=$(dpkg -S "$(realpath "$lib")" 2>/dev/null | head -1 | cut -d: -f1)
  if [ -z "$pkg" ]; then bad "no package owns $lib"
  elif sed 's/ *([^)]*)//g; s/, */\n/g' <<<"$depends" | grep -qxF "$pkg"; then ok
  else bad "$lib comes from $pkg, which Depends ($depends) does not name"; fi
done < <(ldd "$cli" | awk '$3 ~ /^\// {print $3}')
tally package_test
