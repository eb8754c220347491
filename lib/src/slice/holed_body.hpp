// An object whose holes are all convex, as its filled outline less its holes (docs/theory.md,
// "Objects with convex holes"). A glyph's outline of a few hundred corners, cut into convex pieces
// around its holes, gives 100-140 pieces, each summed with a robot's disc polygon; filled, it
// gives one to a few. With every hole H convex, the sum with a convex disc polygon P is
//   A + P = (filled outline + P) less, for each hole, {x : x - P inside H},
// and that set is convex: the intersection of H's edge half-planes, each moved in by P's reach
// across it. The same construction serves the arcs' turning sets with the holes' rotation cores
// and swept hulls in place of the holes.
#pragma once

#include "slice/cover_arrangement.hpp"
#include "slice/deadline.hpp"

#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <optional>
#include <vector>

namespace cagecheck::detail {

/// The filled outline's convex pieces and the holes, in the body frame.
struct HoledBody {
  std::vector<Ring> filled_pieces;  ///< convex, counter-clockwise: they tile the outer ring
  std::vector<Ring> holes;          ///< each strictly convex, counter-clockwise
};

/// The body as a filled outline and convex holes; empty when it has no hole or a hole is not
/// strictly convex (then its convex pieces are summed one by one).
std::optional<HoledBody> holed_body(const PolygonWithHoles& body);

/// {x : x - P lies in Y} for a convex counter-clockwise ring Y and a convex polygon P holding the
/// origin: every edge line of Y moved in by P's largest reach across it. An empty ring when
/// nothing is left; empty (no ring at all) when only a segment or a point is left, where the set
/// has no interior and its boundary cannot be a hole's.
std::optional<Ring> swept_inside(const Ring& y, const Ring& p);

/// Appends a counter-clockwise ring's edges as the boundary of a hole in a region: the region's
/// interior to their right.
void append_hole_boundary(const Ring& hole, std::vector<BoundarySegment>& out);

/// A robot's disc polygons: radius, corner directions, side.
struct RobotDisc {
  Rational radius;
  const DiscDirections& directions;
  DiscBound bound;
};

/// The boundary of -A + P (P the disc polygon, the body A in its frame): the filled outline's
/// sum less each reflected hole's swept_inside, exactly the union of the sums of A's convex
/// pieces. Empty (no boundary) where a hole leaves only a segment or a point.
std::optional<std::vector<BoundarySegment>> holed_sum(const HoledBody& body, const RobotDisc& disc,
                                                      const Deadline& deadline);

/// What the turning parts below take from a spread alone, shared by every radius and corner count
/// of that spread: for the outer model the rotation cores of the filled pieces and the holes'
/// swept hulls, with the core that holds each hull; for the inner model the swept hulls of the
/// filled pieces and the holes' rotation cores. Made by holed_turning.
struct HoledTurning {
  std::vector<Ring> pieces;       ///< per filled piece; an empty ring where its core is empty
  std::vector<Ring> holes;        ///< per hole; an empty ring where its core is empty (inner)
  std::vector<std::size_t> home;  ///< outer: the piece whose core holds each hole's hull
};

/// The spread's sets (outer: `outer` true). Empty where the turning part cannot be built from
/// the holed body: for the outer model where a hole's swept hull is not strictly inside one core
/// and strictly apart from the other cores and the other holes' hulls; for either, a spread too
/// wide for swept hulls (none the arcs use). Then A's own pieces serve.
std::optional<HoledTurning> holed_turning(const HoledBody& body, const ExactRotation& spread,
                                          bool outer);

/// The outer model's turning part: per filled piece L, -core(L) + P_L (P_L facing the core's
/// sides) less, for each hole H whose swept hull lies inside core(L), the set {x : x - P_L inside
/// -swept_hull(H)}: one region per piece, each covered at every orientation of the arc. Empty
/// where a hole's set leaves only a segment or a point (then A's own pieces' cores serve).
std::optional<std::vector<std::vector<BoundarySegment>>> holed_cores(const HoledTurning& outer,
                                                                     const RobotDisc& disc);

/// The inner model's turning part: the union of -swept_hull(L) + P_L over the filled pieces,
/// less {x : x - P inside -core(H)} for each hole H with a core and a set with interior (a
/// superset of every orientation's C-obstacle of the arc: the holes are only taken out where the
/// robot is inside the hole at every one of them).
std::vector<BoundarySegment> holed_swept(const HoledTurning& inner, const RobotDisc& disc,
                                         const Deadline& deadline);

/// Angles of the outward edge normals of -piece (a convex counter-clockwise ring), where a disc
/// polygon summed with it should reach the circle (docs/theory.md, "Disc polygons that face the
/// sides").
std::vector<double> reflected_normals(const Ring& piece);

}  // namespace cagecheck::detail
