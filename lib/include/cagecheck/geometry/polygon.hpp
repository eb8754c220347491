// Exact points and polygons of the plane, the vocabulary of every room above geometry/.
#pragma once

#include <cagecheck/geometry/rational.hpp>

#include <vector>

namespace cagecheck {

/// A point or vector in the plane, exact.
struct Point2 {
  Rational x;
  Rational y;
  friend bool operator==(const Point2&, const Point2&) = default;
};

/// A closed polygonal chain given by its vertices; the last vertex joins the first.
using Ring = std::vector<Point2>;

/// A polygon with holes. After loading, `outer` is counter-clockwise and every hole clockwise.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
};

}  // namespace cagecheck
