#!/usr/bin/python3
"""Scenes of real outlines no one here drew: glyphs of DejaVu Sans (Debian's fonts-dejavu-core),
each a curved object (its TrueType outline as SVG path data, exact: quadratic Bezier curves with
integer control points and their midpoints) among teams of disc robots placed by a fixed rule
(docs/benchmarks.md, "Real shapes").

    /usr/bin/python3 tools/bench/glyph_scenes.py [--font FILE] [--out DIR] [--cli CAGECHECK]

The robots stand by the rule of tools/bench/robot_placement.py (docs/benchmarks.md, "Real
shapes"), in whole font units. With --cli, each scene is verified and its verdict
written as `expected_verdict` (the regression corpus then holds it).
"""
import argparse
import json
import os
import subprocess
import sys

from robot_placement import place_robots

from fontTools.pens.basePen import BasePen
from fontTools.pens.svgPathPen import SVGPathPen
from fontTools.ttLib import TTFont

GLYPHS = "ABOPR8&"
TEAMS = (3, 5, 8)
NAMES = {"&": "ampersand", "8": "eight"}


class SamplingPen(BasePen):
    """The outline's contours as polylines (floating point, for placing robots only)."""

    def __init__(self, glyph_set):
        super().__init__(glyph_set)
        self.contours = []

    def _moveTo(self, p):
        self.contours.append([p])

    def _lineTo(self, p):
        self.contours[-1].append(p)

    def _qCurveToOne(self, p1, p2):
        p0 = self.contours[-1][-1]
        for i in range(1, 17):
            t = i / 16
            self.contours[-1].append(
                tuple((1 - t) ** 2 * a + 2 * t * (1 - t) * b + t * t * c for a, b, c in zip(p0, p1, p2)))

    def _curveToOne(self, p1, p2, p3):
        p0 = self.contours[-1][-1]
        for i in range(1, 17):
            t = i / 16
            self.contours[-1].append(tuple(
                (1 - t) ** 3 * a + 3 * t * (1 - t) ** 2 * b + 3 * t * t * (1 - t) * c + t ** 3 * d
                for a, b, c, d in zip(p0, p1, p2, p3)))

    def _closePath(self):
        pass


def scene_of(char, path, contours, n, font_name):
    ref, radius, robots = place_robots(contours, n)
    name = NAMES.get(char, char)
    return {
        "file": f"{name}-{n}-robots.yaml",
        "text": (
            f"# Glyph '{char}' of {font_name} (fonts-dejavu-core; Bitstream Vera / DejaVu font licence,\n"
            f"# which allows copying and redistribution), its TrueType outline as SVG path data in font\n"
            f"# units, among {n} robots placed by the rule of tools/bench/glyph_scenes.py.\n"
            "version: 1\n"
            f"name: glyph {json.dumps(char)} in {n} robots\n"
            "object:\n"
            f"  path: {json.dumps(path)}\n"
            f"  reference: [{ref[0]}, {ref[1]}]\n"
            "robots:\n"
            + "".join(f"  - {{center: [{x}, {y}], radius: {radius}}}\n" for x, y in robots)),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--font", default="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
    parser.add_argument("--out", default="data/benchmark/glyphs")
    parser.add_argument("--cli", help="cagecheck binary: verify each scene, record its verdict")
    args = parser.parse_args()
    font = TTFont(args.font)
    glyph_set, cmap = font.getGlyphSet(), font.getBestCmap()
    font_name = font["name"].getDebugName(4)
    os.makedirs(args.out, exist_ok=True)
    for char in GLYPHS:
        glyph = glyph_set[cmap[ord(char)]]
        svg, sampler = SVGPathPen(glyph_set), SamplingPen(glyph_set)
        glyph.draw(svg)
        glyph.draw(sampler)
        for n in TEAMS:
            s = scene_of(char, svg.getCommands(), sampler.contours, n, font_name)
            target = os.path.join(args.out, s["file"])
            text = s["text"]
            if args.cli:
                with open(target, "w") as f:
                    f.write(text)
                run = subprocess.run([args.cli, "verify", "--json", target], capture_output=True, text=True)
                verdict = json.loads(run.stdout)["verdict"] if run.stdout else "invalid"
                text = text.replace("object:\n", f"expected_verdict: {verdict}\nobject:\n", 1)
                print(f"{s['file']}: {verdict}", file=sys.stderr)
            with open(target, "w") as f:
                f.write(text)


if __name__ == "__main__":
    main()
