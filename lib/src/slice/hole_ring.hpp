// The plate around its holes as one covered set while the object turns (docs/theory.md, "A
// robot in a hole"). The rotation cores of the body's convex pieces lose to first order where
// two pieces meet at a corner of a hole: a robot wedged in that corner is covered by one piece at
// one end of the arc and by the other at the other end, and by neither piece's core. For an
// object whose outer boundary and holes are convex, the robot centres q (body frame) with the
// robot's disc inside the outer boundary but inside no hole overlap the object; this set stays
// covered over the arc when it is taken as the rotation core of the outer boundary eroded by the
// radius, less the swept hulls of the holes eroded by it: second order at the holes' corners.
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <optional>

namespace cagecheck::detail {

/// A region with holes: `outer` and each of `holes` convex, counter-clockwise, the holes strictly
/// inside the outer ring and strictly apart.
struct HoleRing {
  Ring outer;
  std::vector<Ring> holes;
};

/// Whether the body (body frame) is a convex outer ring with at least one hole, every hole
/// convex: the shape hole_ring needs.
bool convex_with_convex_holes(const PolygonWithHoles& body);

/// The set Y of robot centres (body frame at the arc's sample) such that a robot of `radius`
/// centred at R(phi) y overlaps the object for every |phi| <= the angle of `spread`: the rotation
/// core of P, the outer ring with each edge moved in by at least `radius`, less the swept hulls of
/// the E_k, each hole with its edges moved in by at most `radius` (a hole too small for the robot
/// leaves none). Empty when an E_k is a point or a segment (a disc that just fits), when the body
/// is not convex_with_convex_holes, when P's core is empty, or when a swept hull does not lie
/// strictly inside the core or two of them are not strictly apart (then the labelled region would
/// not be one with holes).
std::optional<HoleRing> hole_ring(const PolygonWithHoles& body, const Rational& radius,
                                  const ExactRotation& spread);

}  // namespace cagecheck::detail
