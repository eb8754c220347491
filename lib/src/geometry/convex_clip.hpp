// A convex ring clipped by a half-plane, exact (eroded obstacles, the energy ceiling).
#pragma once

#include <cagecheck/geometry/polygon.hpp>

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

}  // namespace cagecheck::detail
