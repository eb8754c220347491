// Obstacles eroded by a position error (docs/theory.md, "Obstacles that may be off too"): sets
// that every displaced copy of the obstacle still covers.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <optional>
#include <vector>

namespace cagecheck::detail {

/// The convex counter-clockwise ring `convex` with each edge line moved inward by at least
/// `delta` >= 0: a convex ring inside {x : the disc of radius delta about x lies in `convex`},
/// or nothing when that is empty or has no area.
std::optional<Ring> eroded_convex(const Ring& convex, const Rational& delta);

/// Convex rings whose union lies inside the erosion of the simple counter-clockwise polygon by
/// `delta`: its convex pieces (a triangulation merged greedily) eroded one by one. A disc inside
/// a piece lies inside the polygon, so each eroded piece is inside the polygon's erosion; the
/// union can be smaller than the erosion near the cuts between pieces (conservative).
std::vector<Ring> eroded_pieces(const Ring& polygon, const Rational& delta);

}  // namespace cagecheck::detail
