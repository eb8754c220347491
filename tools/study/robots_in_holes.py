#!/usr/bin/env python3
"""Splits the holed family's study results by whether a robot stands in the object's hole.

    cagecheck generate --family holed --seed 1 --count 10000 --out SCENES
    python3 tools/study/robots_in_holes.py OUT_DIR SCENES [--pairs N]

OUT_DIR holds the chunks of tools/study/crosscheck_study.sh; SCENES the same scenes written by
`generate` (file names holed-1-NNNNN.yaml). A robot is "in a hole" when its centre lies strictly
inside one of the object's holes, decided exactly (the generator's numbers are read as fractions).
Prints the confusion matrix of each group (docs/crosscheck.md, "Holed"). With --pairs N it also
runs `cagecheck decentral` (CAGECHECK, else build/tools/cagecheck) on the first N scenes with a
robot in a hole and counts whether the two neighbour pairs of that robot, and the ring's other
pairs, are closed.

The scene files are read with a pattern for the generator's own layout (one `[x, y]` list per
hole line, one `{center: [x, y], radius: r}` per robot line) rather than a YAML library, so that
the script needs nothing beyond Python.
"""
import json
import os
import re
import subprocess
import sys
from collections import Counter
from fractions import Fraction

from summarize import cagecheck_binary, finished_chunks

NUMBER = r'"?(-?[0-9./e+-]+)"?'
PAIR = re.compile(r"\[\s*" + NUMBER + r"\s*,\s*" + NUMBER + r"\s*\]")
CENTER = re.compile(r"center:\s*" + PAIR.pattern)


def inside(point, ring):
    """Even-odd rule; a point on the boundary never occurs in generated scenes."""
    x, y = point
    crossings = False
    for i in range(len(ring)):
        (x1, y1), (x2, y2) = ring[i], ring[(i + 1) % len(ring)]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            crossings = not crossings
    return crossings


def read_scene(path):
    holes, centres, section = [], [], None
    for line in open(path):
        stripped = line.strip()
        if not line.startswith(" "):
            section = stripped.rstrip(":")
        if section == "object" and stripped.startswith("- ["):
            holes.append([(Fraction(a), Fraction(b)) for a, b in PAIR.findall(stripped)])
        elif section == "robots":
            match = CENTER.search(stripped)
            if match:
                centres.append((Fraction(match.group(1)), Fraction(match.group(2))))
    return holes, centres


def hole_robots(path):
    holes, centres = read_scene(path)
    return [i for i, c in enumerate(centres) if any(inside(c, hole) for hole in holes)]


def scene_path(scenes, index):
    return os.path.join(scenes, f"holed-1-{index:05d}.yaml")


def count_pairs(scenes, inner_robots, limit):
    """inner_robots: the robots in a hole of each scene, by index (from main)."""
    cagecheck = cagecheck_binary()
    chosen = [index for index in sorted(inner_robots) if inner_robots[index]][:limit]
    groups = Counter()
    for index in chosen:
        path, inner = scene_path(scenes, index), inner_robots[index]
        run = subprocess.run([cagecheck, "decentral", path, "--json"], capture_output=True, text=True)
        if run.returncode not in (0, 1):  # 0 closed, 1 open (docs/cli.md)
            sys.exit(f"{path}: cagecheck decentral failed: {run.stderr}")
        report = json.loads(run.stdout)
        touches = [r["robot"] in inner or r["successor"] in inner for r in report["robots"]]
        own = all(r["pair_closed"] for r, t in zip(report["robots"], touches) if t)
        ring = all(r["pair_closed"] for r, t in zip(report["robots"], touches) if not t)
        groups[(own, ring, report["verdict"])] += 1
    print(f"neighbour pairs in the first {len(chosen)} scenes with a robot in a hole:")
    for (own, ring, verdict), n in sorted(groups.items()):
        print(f"  its pairs {'closed' if own else 'open'}, ring's other pairs "
              f"{'closed' if ring else 'open'}, test {verdict}: {n}")


def main(out, scenes):
    """Prints the split matrix; returns the robots in a hole of each study scene, by index."""
    results = {}
    for lines in finished_chunks(out).get("holed", []):
        for line in lines[:-1]:  # the last line is the chunk's summary
            record = json.loads(line)
            results[record["index"]] = (record["decentral"], record["exact"])
    inner_robots = {index: hole_robots(scene_path(scenes, index)) for index in results}
    groups = Counter()
    for index, verdicts in results.items():
        groups[(bool(inner_robots[index]), verdicts)] += 1
    print(f"{len(results)} holed scenes")
    for in_hole in (False, True):
        total = sum(n for (h, _), n in groups.items() if h == in_hole)
        print(f"{'a robot in a hole' if in_hole else 'no robot in a hole'}: {total} scenes")
        for decentral in ("closed", "open"):
            row = "  ".join(f"{exact_verdict} {groups[(in_hole, (decentral, exact_verdict))]}"
                            for exact_verdict in ("caged", "escapes", "undecided"))
            print(f"  decentral_{decentral}  {row}")
    return inner_robots


if __name__ == "__main__":
    if len(sys.argv) == 3:
        main(sys.argv[1], sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[3] == "--pairs":
        count_pairs(sys.argv[2], main(sys.argv[1], sys.argv[2]), int(sys.argv[4]))
    else:
        sys.exit(__doc__)
