#!/usr/bin/env bash
# The quick start and the test command compile the library and the CLI with the same flags
# (issue 36, item 6): `tools/setup.sh main` configures without tests, benchmarks and (on a fresh
# machine) pybind11, `tools/setup.sh` with all three in the same build directory, and a flag
# that differs between the two (position-independent code once did) builds everything again.
# A scratch configuration as the quick start makes it, with the Python package off as it is
# without pybind11, must give every library and CLI source the compile command of this build.
# Usage: same_flags_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$(realpath "$1")
source_dir=$(realpath "$2")
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"
scratch="$work/quickstart-build"
type=$(grep -s '^CMAKE_BUILD_TYPE:' "$build/CMakeCache.txt" | cut -d= -f2)
if cmake -S "$source_dir" -B "$scratch" -DCMAKE_BUILD_TYPE="$type" -DCAGECHECK_BUILD_TESTS=OFF \
     -DCAGECHECK_BUILD_BENCH=OFF -DCAGECHECK_BUILD_PYTHON=OFF > "$work/configure.log" 2>&1; then ok
else bad "configure as the quick start does"; tail -5 "$work/configure.log"; tally same_flags; exit 1; fi
/usr/bin/python3 - "$build" "$scratch" <<'PY' && ok || bad "compile commands differ between the quick start's configuration and this build's"
import json, sys
build, scratch = sys.argv[1], sys.argv[2]
def commands(d):
    out = {}
    for c in json.load(open(f"{d}/compile_commands.json")):
        # The library's and the CLI's own objects (the tests compile some CLI files too).
        if "CMakeFiles/cagecheck.dir/" in c["command"] or "CMakeFiles/cagecheck_cli.dir/" in c["command"]:
            # The build directory's own path and the object file's place are not flags.
            words = c["command"].replace(d, "BUILD").split()
            out[c["file"].replace(d, "BUILD")] = [w for w in words if not w.startswith(("-o", "BUILD/")) and "CMakeFiles" not in w]
    return out
a, b = commands(build), commands(scratch)
differ = [f for f in b if f in a and a[f] != b[f]]
for f in differ[:3]:
    print("differs:", f, "\n  test build:", " ".join(a[f]), "\n  quick start:", " ".join(b[f]))
missing = [f for f in b if f not in a]
assert b and not differ and not missing, (len(differ), missing[:3])
print(f"same compile command for {len(b)} library and CLI sources")
PY
tally same_flags
