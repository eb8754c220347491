"""The rule that places a team of disc robots around an outline, for the real shapes' scenes
(tools/bench/glyph_scenes.py, tools/bench/esicup_scenes.py; docs/benchmarks.md, "Real shapes").
Floating point: it only proposes where robots stand; the scenes' numbers are whole units and
verify decides them exactly.

For an outline of size s (the larger side of its bounding box) and n robots: each robot has radius
s/10; robot k stands on the ray from the reference point (the outer contour's area centroid,
rounded to whole units) at the angle 2 pi k / n + pi / (2 n), beyond the outline's farthest
crossing of that ray by its radius plus a gap of s/30, then pushed out along the ray (by s/60 at a
time) until its disc keeps s/100 from the outline. Coordinates are rounded to whole units.
"""
import math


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


def place_robots(contours, n):
    """The reference point, the robots' radius and their centres for a team of n."""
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
    return ref, radius, robots
