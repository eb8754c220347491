// A convex ring clipped by a half-plane, exact (eroded obstacles, the energy ceiling).
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <optional>
#include <vector>

namespace cagecheck::detail {

/// The half-plane a x + b y <= c.
struct HalfPlane {
  Rational a, b, c;
  Rational value(const Point2& p) const { return a * p.x + b * p.y - c; }
};

/// The convex counter-clockwise ring `ring` intersected with `h` (Sutherland and Hodgman: corners
/// inside kept, each edge crossing the line gives its crossing point), repeated corners dropped;
/// fewer than three corners when little or nothing is left.
Ring clipped_convex(const Ring& ring, const HalfPlane& h);

/// The intersection of half-planes, when it is a polygon with interior, in O(n log n) and with
/// every corner the meeting point of two of the given lines (no crossing of crossings, whose
/// numbers grow with each clip of clipped_convex): a strictly convex counter-clockwise ring, each
/// half-plane checked to hold it. Empty (no ring) when the intersection is empty, a segment or a
/// point, unbounded, or not found so: callers that need to tell those apart clip.
std::optional<Ring> half_plane_polygon(std::vector<HalfPlane> planes);

}  // namespace cagecheck::detail
