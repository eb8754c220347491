// Rational polygons provably inside or outside a disc (docs/theory.md, slices and arcs).
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <vector>

namespace cagecheck {

/// Which side of the disc the polygon is on.
enum class DiscBound {
  Inscribed,      ///< every vertex on the circle: the polygon lies inside the disc
  Circumscribed,  ///< every edge on a tangent line: the polygon contains the disc
};

/// A convex counter-clockwise polygon with `vertices` corners (>= 4), centred at the origin, that
/// is inside (Inscribed) or contains (Circumscribed) the disc of radius `radius`. Its corners lie
/// on rational points of the unit circle scaled by `radius`, spread almost uniformly, so every
/// coordinate is exact.
Ring disc_polygon(const Rational& radius, int vertices, DiscBound bound);

/// The same polygon with a corner (Inscribed) or a tangent point (Circumscribed) added within
/// 1e-8 rad of each direction in `facing` (radians), so that it reaches the circle there: summed
/// with a convex polygon whose outward edge normals are `facing`, it offsets each of those edges
/// by the radius itself (to within about 1e-8 of it), not by the polygon's smaller (larger) reach
/// between corners. A direction within 1e-7 rad of a corner already there adds nothing.
Ring disc_polygon(const Rational& radius, int vertices, DiscBound bound,
                  const std::vector<double>& facing);

/// The corner directions of disc_polygon's `vertices` corners: exact rotations near 2 pi k / m,
/// the same for every radius. Making them (each angle bounded in MPFR) costs more than placing
/// the polygon, so a caller that draws many polygons of one corner count keeps them.
struct DiscDirections {
  explicit DiscDirections(int vertices);
  int vertices;
  std::vector<ExactRotation> spread;
};

/// disc_polygon(radius, directions.vertices, bound, facing), from kept directions: the same
/// polygon, exactly.
Ring disc_polygon(const Rational& radius, const DiscDirections& directions, DiscBound bound,
                  const std::vector<double>& facing = {});

}  // namespace cagecheck
