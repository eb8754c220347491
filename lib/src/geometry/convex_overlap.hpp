// Exact tests between convex polygons and triangles, for the pose tests above geometry/ (the
// object against the scene, the witness validator's legs, the tiling check) and the slices' sets
// with holes (a robot in a hole, an object with convex holes).
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <vector>

namespace cagecheck::detail {

/// Interiors of two convex counter-clockwise polygons overlap (separating-axis test: they are
/// disjoint iff the line of some edge weakly separates them).
bool convex_interiors_overlap(const Ring& a, const Ring& b);

/// Every turn of the ring strictly to the left: a convex counter-clockwise ring with no collinear
/// corner (at least three corners).
bool strictly_convex_ccw(const Ring& ring);

/// Every corner of `inner` strictly inside the convex counter-clockwise ring `outer` (so all of
/// `inner`, when it is convex, lies in `outer`'s interior).
bool convex_strictly_inside(const Ring& inner, const Ring& outer);

/// Two convex counter-clockwise rings strictly apart: an edge of one has all of the other
/// strictly on its outer side.
bool convex_strictly_apart(const Ring& a, const Ring& b);

/// Squared distance from a point to a closed triangle (0 inside).
Rational squared_distance_to_triangle(const Point2& p, const Ring& triangle);

/// The world placement p + R (t) of one body-frame triangle (any ring).
Ring placed(const Ring& body_triangle, const ExactRotation& rotation, const Point2& position);

/// The world placement p + R (t) of body-frame triangles.
std::vector<Ring> placed(const std::vector<Ring>& body_triangles, const ExactRotation& rotation,
                         const Point2& position);

}  // namespace cagecheck::detail
