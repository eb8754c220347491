// A triangulation of a polygon with holes in plain rationals, without CGAL: the independent
// witness validator's own (docs/theory.md, "The witness validator"), so that it shares no
// geometry code with the slices it checks. The validator still checks the result
// (tiling_check.hpp) before it uses it.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <vector>

namespace cagecheck::detail {

/// Counter-clockwise triangles with positive area, corners at vertices of `polygon`, that tile
/// it: each hole bridged to the outer boundary (from its rightmost vertex to a vertex it sees),
/// then ears clipped, an ear being a convex corner whose triangle holds no other vertex, not
/// even on its boundary. `polygon`: simple rings, holes inside the outer ring and apart.
/// Throws std::runtime_error when no ear is left (the input was not such a polygon).
std::vector<Ring> ear_clipped_triangles(const PolygonWithHoles& polygon);

}  // namespace cagecheck::detail
