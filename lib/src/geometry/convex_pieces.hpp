// Convex decomposition and sums of convex pieces. Minkowski sums are built as unions of convex
// sums of the pieces, a construction that cannot lose holes (issue 2; docs/theory.md, "Minkowski
// sums that keep their holes"):
// (union of T_i) + P = union of (T_i + P), and for convex pieces with interior,
// int(T + P) = T + int(P), so the union of the open pieces is the open C-obstacle exactly.
#pragma once

#include "geometry/cgal_kernel.hpp"

#include <vector>

namespace cagecheck::detail {

using ConvexPiece = std::vector<KPoint>;  ///< convex, counter-clockwise, no repeated points

/// Triangles covering the polygon with holes exactly (their interiors disjoint).
/// Preconditions (checked by scene validation): outer ring counter-clockwise and simple, holes
/// clockwise, simple, strictly inside and pairwise disjoint.
std::vector<Ring> triangulate(const PolygonWithHoles& polygon);

/// Convex pieces with disjoint interiors covering the same set as `triangles` (counter-clockwise
/// triangles that tile a polygon, as triangulate() gives): neighbouring pieces are merged while
/// the merged piece stays convex (Hertel and Mehlhorn's greedy rule), and vertices left
/// collinear are dropped. Minkowski sums are unions over the pieces, so fewer pieces mean fewer
/// sums (for a sum of two polygons, the square of the count).
std::vector<Ring> merged_convex(const std::vector<Ring>& triangles);

/// The convex Minkowski sum a + b of two convex counter-clockwise polygons.
ConvexPiece convex_sum(const ConvexPiece& a, const ConvexPiece& b);

}  // namespace cagecheck::detail
