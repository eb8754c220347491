#!/usr/bin/env python3
"""Sums the chunks of tools/study/crosscheck_study.sh into one confusion matrix per family.

    python3 tools/study/summarize.py OUT_DIR

Prints, per family, the finished chunks, the matrix (decentralized closed/open x exact
caged/escapes/undecided), the disagreements and the median and largest verify time.
"""
import glob
import json
import os
import sys
from collections import defaultdict


def cagecheck_binary():
    """The CLI the study scripts run: CAGECHECK if set, else this checkout's build."""
    here = os.path.dirname(os.path.abspath(__file__))
    return os.environ.get("CAGECHECK", os.path.join(here, "..", "..", "build", "tools", "cagecheck"))


def finished_chunks(out):
    """The JSON lines of every finished chunk (one ending in its summary), by family."""
    families = defaultdict(list)
    for path in glob.glob(os.path.join(out, "*-*.jsonl")):
        family = os.path.basename(path).rsplit("-", 1)[0]
        lines = open(path).read().splitlines()
        if not lines or '"summary"' not in lines[-1]:
            continue
        families[family].append(lines)
    return families


def main(out):
    families = finished_chunks(out)
    for family in sorted(families):
        matrix = defaultdict(int)
        seconds, disagreements, scenes, chunks = [], [], 0, 0
        for lines in families[family]:
            summary = json.loads(lines[-1])["summary"]
            chunks += 1
            scenes += summary["finished"]
            for row in ("decentral_closed", "decentral_open"):
                for column, count in summary[row].items():
                    matrix[(row, column)] += count
            for line in lines[:-1]:
                record = json.loads(line)
                seconds.append(record.get("seconds", 0.0))
                if record.get("disagreement"):
                    disagreements.append(f'{record["disagreement"]}: {record["name"]}')
        seconds.sort()
        print(f"{family}: {scenes} scenes in {chunks} chunks")
        for row in ("decentral_closed", "decentral_open"):
            cells = "  ".join(f"{column} {matrix[(row, column)]}" for column in ("caged", "escapes", "undecided"))
            print(f"  {row:17} {cells}")
        if seconds:
            print(f"  verify seconds: median {seconds[len(seconds) // 2]:.3f}, largest {seconds[-1]:.1f}")
        for d in disagreements:
            print(f"  {d}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
