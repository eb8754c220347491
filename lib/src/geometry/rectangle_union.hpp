// The union of axis-aligned rectangles with disjoint interiors (the cells of a caging region, of
// one class) as polygons with holes, exactly: shared sides cancel, what is left is traced into
// rings (docs/cli.md, `region --json`).
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <vector>

namespace cagecheck::detail {

/// A closed rectangle [x0, x1] x [y0, y1], x0 < x1 and y0 < y1.
struct Rectangle {
  Rational x0, y0, x1, y1;
};

/// The union of `rectangles` (interiors disjoint) as polygons: each outer ring counter-clockwise
/// with its holes clockwise, no two consecutive sides collinear. Where two parts of the union
/// touch at a corner only, they are separate polygons (each ring is simple).
std::vector<PolygonWithHoles> rectangle_union(const std::vector<Rectangle>& rectangles);

/// The total length of the polygons' rings (floating point, for reading).
double boundary_length(const std::vector<PolygonWithHoles>& polygons);

}  // namespace cagecheck::detail
