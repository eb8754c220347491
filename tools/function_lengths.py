#!/usr/bin/env python3
"""The longest functions of the library and the CLI, from Universal Ctags' end lines.

    tools/function_lengths.py [--limit N] [--top K] [DIR...]

Lists the K longest functions (default 10) of DIR (default lib tools/cagecheck) and fails
(exit 1) when one has N lines or more (default 80): a function that long does more than one
thing, and the house rule keeps every function readable at once (docs/architecture.md).
"""
import argparse
import os
import shutil
import subprocess
import sys


def functions(dirs):
    out = subprocess.run(
        ["ctags", "-R", "--languages=C++", "--c++-kinds=f", "--fields=+ne", "-f", "-", *dirs],
        capture_output=True, text=True, check=True).stdout
    for row in out.splitlines():
        cols = row.split("\t")
        fields = dict(c.split(":", 1) for c in cols[3:] if ":" in c)
        if "line" in fields and "end" in fields:
            yield int(fields["end"]) - int(fields["line"]) + 1, cols[1], int(fields["line"]), cols[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("--top", type=int, default=10)
    parser.add_argument("dirs", nargs="*", default=["lib", "tools/cagecheck"])
    args = parser.parse_args()
    if not shutil.which("ctags"):
        print("function_lengths: Universal Ctags (Debian package universal-ctags) is needed", file=sys.stderr)
        return 2
    # Paths are the repository's (this file is in tools/), wherever it is run from.
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    found = sorted(functions(args.dirs), reverse=True)
    for length, path, line, name in found[: args.top]:
        print(f"{length:5d}  {path}:{line}  {name}")
    long = [f for f in found if f[0] >= args.limit]
    if long:
        print(f"function_lengths: {len(long)} function(s) of {args.limit} lines or more", file=sys.stderr)
        return 1
    print(f"function_lengths: every function of {', '.join(args.dirs)} is under {args.limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
