// Exact tests between convex polygons and triangles, for the pose tests above geometry/ (the
// object against the scene, the witness validator's legs, the tiling check).
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <vector>

namespace cagecheck::detail {

/// Interiors of two convex counter-clockwise polygons overlap (separating-axis test: they are
/// disjoint iff the line of some edge weakly separates them).
bool convex_interiors_overlap(const Ring& a, const Ring& b);

/// Squared distance from a point to a closed triangle (0 inside).
Rational squared_distance_to_triangle(const Point2& p, const Ring& triangle);

/// The world placement p + R (t) of one body-frame triangle (any ring).
Ring placed(const Ring& body_triangle, const ExactRotation& rotation, const Point2& position);

/// The world placement p + R (t) of body-frame triangles.
std::vector<Ring> placed(const std::vector<Ring>& body_triangles, const ExactRotation& rotation,
                         const Point2& position);

}  // namespace cagecheck::detail
