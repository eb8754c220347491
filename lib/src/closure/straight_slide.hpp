// A plan, in floating point, for the simplest escapes of all: the object slides straight out at
// its start orientation. Only a plan: the verifier turns a direction into an exact witness and
// the independent validator decides (docs/theory.md, "Over every orientation"); a direction that
// fails costs one translation test and no arrangement.
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck::detail {

struct SlidePlan {
  double x = 0, y = 0;   ///< unit direction of the reference point's motion
  double clearance = 0;  ///< floating-point distance the swept object keeps from everything
};

/// Up to `max_plans` directions along which the object, turned by `angle` (radians) at its start
/// and translated by `length`, seems to keep clear of every robot and obstacle, widest clearance
/// first. The
/// directions tried: evenly spaced ones, the object's edge directions (a slot's walls are
/// parallel to its way out) and the middles of the angular gaps between neighbouring robots.
std::vector<SlidePlan> plan_slides(const Scene& scene, double angle, double length, int max_plans);

}  // namespace cagecheck::detail
