#!/usr/bin/python3
"""Command output quoted in README.md and docs/*.md, checked against the current build.

A quote is a fenced block right after a marker line

    <!-- output: cagecheck ARGS... -->

It must be what `cagecheck ARGS...` prints (stdout, then stderr), run from the repository root,
except for timing (lines whose first word is `time`, and `N s` figures): those differ from run to
run. `--check` (the test, in the README's test command) fails on any difference; `--update`
rewrites the quotes from the current build.

    /usr/bin/python3 tools/doc_quotes.py --check  --cli build/tools/cagecheck
    /usr/bin/python3 tools/doc_quotes.py --update --cli build/tools/cagecheck
"""
import argparse
import pathlib
import re
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MARKER = re.compile(r"^<!-- output: cagecheck ([^\n]*) -->\n```\n(.*?)```\n", re.M | re.S)


def run(cli, args):
    p = subprocess.run([cli] + shlex.split(args), cwd=ROOT, capture_output=True, text=True, timeout=600)
    return p.stdout + p.stderr


def timeless(text):
    """The text without what depends on the run: timing lines and seconds."""
    out = []
    for line in text.splitlines():
        words = line.split()
        if words and words[0] == "time":
            continue
        out.append(re.sub(r"\b\d+(\.\d+)? s\b", "N s", line.rstrip()))
    return "\n".join(out).strip()


def files():
    return [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--update", action="store_true")
    parser.add_argument("--cli", default=str(ROOT / "build/tools/cagecheck"))
    a = parser.parse_args()
    cli = str(pathlib.Path(a.cli).resolve())
    quotes = stale = 0
    for path in files():
        text = path.read_text()
        changed = False

        def replace(m):
            nonlocal quotes, stale, changed
            quotes += 1
            now = run(cli, m.group(1))
            if timeless(now) == timeless(m.group(2)):
                return m.group(0)
            stale += 1
            if a.check:
                print(f"{path.relative_to(ROOT)}: `cagecheck {m.group(1)}` now prints:\n{now}\n"
                      f"but the quote says:\n{m.group(2)}", file=sys.stderr)
                return m.group(0)
            changed = True
            return f"<!-- output: cagecheck {m.group(1)} -->\n```\n{now}```\n"

        new = MARKER.sub(replace, text)
        if changed:
            path.write_text(new)
    if quotes == 0:
        print("doc_quotes: no quotes found", file=sys.stderr)
        return 1
    verb = "stale" if a.check else "rewritten"
    print(f"doc_quotes: {quotes} quotes, {stale} {verb}")
    return 1 if a.check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
