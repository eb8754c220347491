#!/usr/bin/python3
"""Scenes of real outlines no one here drew: glyphs of DejaVu Sans (Debian's fonts-dejavu-core),
each a curved object (its TrueType outline as SVG path data, exact: quadratic Bezier curves with
integer control points and their midpoints) among teams of disc robots placed by a fixed rule
(docs/benchmarks.md, "Real shapes").

    /usr/bin/python3 tools/bench/glyph_scenes.py [--font FILE] [--out DIR] [--cli CAGECHECK]

The rule, for a glyph of size s (the larger side of its bounding box, in font units) and a team of
n robots: each robot has radius s/10; robot k stands on the ray from the reference point (the
outer contour's area centroid, rounded to whole units) at the angle 2 pi k / n + pi / (2 n),
beyond the outline's farthest crossing of that ray by its radius plus a gap of s/30, then
pushed out along the ray (by s/60 at a time) until its disc keeps s/100 from the outline.
Coordinates are rounded to whole font units. With --cli, each scene is verified and its verdict
written as `expected_verdict` (the regression corpus then holds it).
"""
import argparse
import json
import math
import os
import subprocess
import sys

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


def area_and_centroid(ring):
    a = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]):
        w = x0 * y1 - x1 * y0
        a += w
        cx += (x0 + x1) * w
        cy += (y0 + y1) * w
    return a / 2, (cx / (3 * a), cy / (3 * a))


def segment_distance(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = dx * dx + dy * dy
    t = 0 if length == 0 else max(0, min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def distance_to_outline(p, contours):
    return min(segment_distance(p, a, b) for ring in contours for a, b in zip(ring, ring[1:] + ring[:1]))


def farthest_crossing(origin, u, ring):
    """The largest t with origin + t u on the ring (0 when none)."""
    best = 0.0
    for a, b in zip(ring, ring[1:] + ring[:1]):
        ex, ey = b[0] - a[0], b[1] - a[1]
        den = u[0] * ey - u[1] * ex
        if abs(den) < 1e-12:
            continue
        wx, wy = a[0] - origin[0], a[1] - origin[1]
        t = (wx * ey - wy * ex) / den
        s = (wx * u[1] - wy * u[0]) / den
        if t > 0 and 0 <= s <= 1:
            best = max(best, t)
    return best


def scene_of(char, path, contours, n, font_name):
    outer = max(contours, key=lambda r: abs(area_and_centroid(r)[0]))
    _, (cx, cy) = area_and_centroid(outer)
    ref = (round(cx), round(cy))
    xs = [x for r in contours for x, _ in r]
    ys = [y for r in contours for _, y in r]
    size = max(max(xs) - min(xs), max(ys) - min(ys))
    radius, gap = round(size / 10), size / 30
    robots = []
    for k in range(n):
        angle = 2 * math.pi * k / n + math.pi / (2 * n)
        u = (math.cos(angle), math.sin(angle))
        d = farthest_crossing(ref, u, outer) + radius + gap
        while True:
            c = (round(ref[0] + d * u[0]), round(ref[1] + d * u[1]))
            if distance_to_outline(c, contours) >= radius + size / 100:
                break
            d += size / 60
        robots.append(c)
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
