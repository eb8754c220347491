#!/usr/bin/python3
"""Scenes of real part outlines no one here drew: garment pieces of the ESICUP irregular
cutting-and-packing data sets SWIM and SHIRTS (data/benchmark/esicup/outlines.json; source and
licence in data/benchmark/README.md), each a polygonal object among teams of disc robots placed by
the rule of tools/bench/robot_placement.py (docs/benchmarks.md, "Real shapes").

    /usr/bin/python3 tools/bench/esicup_scenes.py [--out DIR] [--cli CAGECHECK]

With --cli, each scene is verified and its verdict written as `expected_verdict` (the regression
corpus then holds it).
"""
import argparse
import json
import os
import subprocess
import sys

from robot_placement import place_robots

TEAMS = (3, 5, 8)
HERE = os.path.dirname(os.path.abspath(__file__))


def scaled(ring):
    """The ring times the power of ten that makes its size at least 100 (whole robots' radii in
    the data set's coarse units: SHIRTS' pieces are a few units wide), and that factor."""
    xs, ys = [p[0] for p in ring], [p[1] for p in ring]
    size, factor = max(max(xs) - min(xs), max(ys) - min(ys)), 1
    while size * factor < 100:
        factor *= 10
    return [[x * factor, y * factor] for x, y in ring], factor


def scene_text(set_name, item, ring, n):
    ring, factor = scaled(ring)
    ref, radius, robots = place_robots([[tuple(p) for p in ring]], n)
    vertices = ", ".join(f"[{x}, {y}]" for x, y in ring)
    return (
        f"# Piece {item} of the ESICUP data set {set_name.upper()} (garment pieces; see\n"
        f"# data/benchmark/README.md for the source and licence){', its units times ' + str(factor) if factor > 1 else ''},\n"
        f"# among {n} robots placed by the rule of tools/bench/robot_placement.py.\n"
        "version: 1\n"
        f"name: {set_name} piece {item} in {n} robots\n"
        "object:\n"
        f"  vertices: [{vertices}]\n"
        f"  reference: [{ref[0]}, {ref[1]}]\n"
        "robots:\n"
        + "".join(f"  - {{center: [{x}, {y}], radius: {radius}}}\n" for x, y in robots))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--outlines",
                        default=os.path.join(HERE, "..", "..", "data", "benchmark", "esicup", "outlines.json"))
    parser.add_argument("--out", default="data/benchmark/esicup")
    parser.add_argument("--cli", help="cagecheck binary: verify each scene, record its verdict")
    args = parser.parse_args()
    with open(args.outlines) as f:
        sets = json.load(f)["sets"]
    os.makedirs(args.out, exist_ok=True)
    for set_name, pieces in sets.items():
        for piece in pieces:
            for n in TEAMS:
                name = f"{set_name}-{piece['item']}-{n}-robots.yaml"
                target = os.path.join(args.out, name)
                text = scene_text(set_name, piece["item"], piece["vertices"], n)
                if args.cli:
                    with open(target, "w") as f:
                        f.write(text)
                    run = subprocess.run([args.cli, "verify", "--json", target], capture_output=True,
                                         text=True)
                    verdict = json.loads(run.stdout)["verdict"] if run.stdout else "invalid"
                    text = text.replace("object:\n", f"expected_verdict: {verdict}\nobject:\n", 1)
                    print(f"{name}: {verdict} {json.loads(run.stdout).get('seconds', 0):.2f} s"
                          if run.stdout else f"{name}: {run.stderr.strip()}", file=sys.stderr)
                with open(target, "w") as f:
                    f.write(text)


if __name__ == "__main__":
    main()
