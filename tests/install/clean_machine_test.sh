#!/usr/bin/env bash
# The Debian package on a clean Debian 12 (docs/library.md): a minimal bookworm made by
# debootstrap in a folder, the .deb installed there by apt — which must bring every dependency
# from Debian's registry, since nothing else is in that system — then `cagecheck verify` and
# `cagecheck validate` run inside it on bundled scenes. Not a ctest entry: it needs root,
# debootstrap, Debian's package registry and a few minutes; tests/install/package_test.sh is the
# suite's offline check of the same package.
#   sudo bash tests/install/clean_machine_test.sh BUILD_DIR DATA_DIR [ROOT_DIR]
set -uo pipefail
build=$(realpath "$1")
data=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../support/tally.sh"
root=${3:-$work/bookworm}

if (cd "$build" && cpack -G DEB -B "$work/pkg") >"$work/cpack.log" 2>&1; then ok; else bad "cpack -G DEB"; cat "$work/cpack.log"; fi
deb=$(ls "$work"/pkg/cagecheck_*.deb | head -1)
if [ ! -d "$root/usr/bin" ]; then
  if debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >"$work/debootstrap.log" 2>&1; then ok
  else bad "debootstrap bookworm"; tail -5 "$work/debootstrap.log"; tally clean_machine_test; exit 1; fi
fi
cp "$deb" "$root/tmp/cagecheck.deb"
cp "$data/examples/square-four-touching.yaml" "$data/examples/square-two-robots.yaml" "$root/tmp/"
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root "$@"; }
if in_root apt-get update -qq >"$work/apt.log" 2>&1 &&
   in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq /tmp/cagecheck.deb >>"$work/apt.log" 2>&1; then ok
else bad "apt-get install ./cagecheck.deb on the clean system"; tail -20 "$work/apt.log"; fi
out=$(in_root cagecheck verify /tmp/square-four-touching.yaml); rc=$?
if [ "$rc" -eq 0 ] && grep -q 'verdict *caged' <<<"$out"; then ok; else bad "verify square-four-touching: exit $rc"; echo "$out"; fi
in_root cagecheck verify --witness /tmp/w.json /tmp/square-two-robots.yaml >/dev/null; rc=$?
if [ "$rc" -eq 1 ] && in_root cagecheck validate /tmp/square-two-robots.yaml /tmp/w.json >/dev/null; then ok
else bad "verify/validate square-two-robots: exit $rc"; fi
echo "installed on the clean system: $(in_root dpkg-query -W -f='${Package} ${Version}\n' cagecheck) with" \
     "$(in_root dpkg-query -W -f='${Package}\n' | wc -l) packages in all"
tally clean_machine_test
