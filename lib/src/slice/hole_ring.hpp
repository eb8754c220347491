// The plate around a hole as one covered set while the object turns (docs/theory.md, "A robot
// in a hole"). The rotation cores of the body's convex pieces lose to first order where two
// pieces meet at a corner of a hole: a robot wedged in that corner is covered by one piece at
// one end of the arc and by the other at the other end, and by neither piece's core. For an
// object whose outer boundary and single hole are convex, the robot centres q (body frame) with
// the robot's disc inside the outer boundary but not inside the hole overlap the object; this set
// stays covered over the arc when it is taken as the rotation core of the outer boundary eroded
// by the radius, less the swept hull of the hole eroded by it: second order at the hole's
// corners.
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <optional>

namespace cagecheck::detail {

/// A region with one hole: `outer` and `hole` convex, counter-clockwise, the hole strictly inside
/// the outer ring.
struct HoleRing {
  Ring outer;
  Ring hole;
};

/// Whether the body (body frame) is one convex outer ring with one convex hole: the shape
/// hole_ring needs.
bool one_convex_hole(const PolygonWithHoles& body);

/// The set Y of robot centres (body frame at the arc's sample) such that a robot of `radius`
/// centred at R(phi) y overlaps the object for every |phi| <= the angle of `spread`: the rotation
/// core of P, the outer ring with each edge moved in by at least `radius`, less the swept hull of
/// E, the hole with each edge moved in by at most `radius`. Empty when the body is not
/// one_convex_hole, when P's core or E is empty, or when E's swept hull does not lie strictly
/// inside the core (then the labelled region would not be a ring).
std::optional<HoleRing> hole_ring(const PolygonWithHoles& body, const Rational& radius,
                                  const ExactRotation& spread);

}  // namespace cagecheck::detail
