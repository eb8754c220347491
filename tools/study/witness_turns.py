#!/usr/bin/env python3
"""How far the escape witnesses of a family's false closures turn the object.

    python3 tools/study/witness_turns.py OUT_DIR/disagreements/FAMILY

Reads every false-closure-*.witness.json there (saved by `crosscheck --save-disagreements`) and
prints the count and the smallest, median and largest turn, in degrees: the range of orientations
along each path (the poses' `theta`, the angle unwrapped along the path, written for reading beside the
exact rational cos/sin pairs: docs/cli.md). docs/crosscheck.md quotes these figures.
"""
import glob
import json
import math
import os
import statistics
import sys


def main(directory):
    turns = []
    for path in glob.glob(os.path.join(directory, "false-closure-*.witness.json")):
        thetas = [pose["theta"] for pose in json.load(open(path))["poses"]]
        turns.append(math.degrees(max(thetas) - min(thetas)))
    if not turns:
        sys.exit(f"no false-closure witnesses in {directory}")
    turns.sort()
    median = statistics.median(turns)
    print(f"{len(turns)} witnesses; turn: smallest {turns[0]:.0f}, median {median:.0f}, "
          f"largest {turns[-1]:.0f} degrees; {sum(t < 1 for t in turns)} turn less than 1 degree")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
