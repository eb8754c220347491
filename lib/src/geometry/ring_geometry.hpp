// Exact predicates on rings and segments in plain rationals (no CGAL). Used by scene validation,
// the penetration test and (later) the witness validator, which must stay independent of the
// arrangement code (docs/theory.md, "Over every orientation").
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <functional>
#include <optional>
#include <string>

namespace cagecheck::geom {

/// Sign of the cross product (b - a) x (c - a): +1 left turn, -1 right turn, 0 collinear.
int orientation(const Point2& a, const Point2& b, const Point2& c);

/// Exact polar order about `about`: angle in [0, pi) before [pi, 2 pi), then counter-clockwise
/// (the cross product), then nearer first.
bool polar_less(const Point2& about, const Point2& a, const Point2& b);

/// Twice the signed area (positive for counter-clockwise rings).
Rational twice_signed_area(const Ring& ring);

/// Closed segments [a, b] and [c, d] share at least one point.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Squared distance from p to the closed segment [a, b].
Rational squared_distance_to_segment(const Point2& p, const Point2& a, const Point2& b);

/// Squared distance from the closed segment [a, b] (a point when a == b) to the boundary of
/// `polygon`, its outer ring and holes: 0 when they meet.
Rational squared_distance_to_boundary(const Point2& a, const Point2& b,
                                      const PolygonWithHoles& polygon);

/// Where a point lies relative to a ring (a simple polygon's boundary).
enum class Side { Inside, OnBoundary, Outside };
Side side_of_ring(const Point2& p, const Ring& ring);

/// Where a point lies relative to a polygon with holes (holes are excluded, their boundary is the
/// polygon's boundary).
Side side_of_polygon(const Point2& p, const PolygonWithHoles& polygon);

/// A defect of a ring, with the vertex or edge indices it concerns.
struct RingDefect {
  enum class Kind { TooFewVertices, ZeroArea, SelfIntersection } kind;
  int first = -1;   ///< vertex index (TooFew: count) or first edge index
  int second = -1;  ///< second edge index for SelfIntersection
  std::string describe() const;
};

/// Removes repeated consecutive vertices (including a last vertex equal to the first).
Ring without_repeated_vertices(const Ring& ring);

/// The corners at which the ring turns strictly left, in order: what clipping a convex
/// counter-clockwise ring leaves once its collinear and repeated corners are dropped.
Ring left_turning_corners(const Ring& ring);

/// Checks that a ring (already without repeated consecutive vertices) is a simple polygon of
/// nonzero area: at least 3 vertices, no edge touching a non-adjacent edge, no adjacent edges
/// folding back over each other. Edge i joins vertex i to vertex i+1.
std::optional<RingDefect> ring_defect(const Ring& ring);

/// The first pair (edge of a, edge of b) of closed edges that share a point, skipping the pairs
/// for which `skip(i, j)` holds; `a` and `b` may be the same ring. Edge i joins vertex i to i+1.
/// Sorted by x so that only edges with overlapping x-ranges are compared.
std::optional<std::pair<int, int>> first_touching_edges(const Ring& a, const Ring& b,
                                                        const std::function<bool(int, int)>& skip);

/// Some edge of `a` touches some edge of `b`: returns the pair of edge indices.
std::optional<std::pair<int, int>> rings_touch(const Ring& a, const Ring& b);

/// The ring reversed if needed so that it is counter-clockwise (ccw = true) or clockwise.
Ring oriented(const Ring& ring, bool ccw);

/// An object in its body frame: every vertex minus its reference point.
PolygonWithHoles body_frame(const PolygonWithHoles& object, const Point2& reference);

/// Area centroid of a polygon with holes (holes subtracted). Precondition: nonzero area.
Point2 area_centroid(const PolygonWithHoles& polygon);

/// The smallest axis-aligned box holding some points.
struct BoundingBox {
  Rational xmin, ymin, xmax, ymax;
  Rational width() const { return xmax - xmin; }
  Rational height() const { return ymax - ymin; }
};
/// The bounding box of `points` (not empty).
BoundingBox bounding_box(const std::vector<Point2>& points);

}  // namespace cagecheck::geom
