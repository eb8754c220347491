// Where an escape squeezes through (margin's critical orientation): display figures only.
#pragma once

#include <cagecheck/quality/robustness_margin.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace cagecheck::detail {

/// How close an escape comes to one robot: the least gap along it (negative: the path cuts into
/// the disc), the direction from the object's nearest point to the robot's centre there (not
/// normalized), and the orientation. Floating point, for choosing, never for a verdict.
struct RobotApproach {
  double gap;
  double dx, dy;
  double theta;
};

/// Each robot's closest approach along `witness` (its poses and 16 points on each leg).
std::vector<RobotApproach> closest_approaches(const Scene& scene, const EscapeWitness& witness);

/// Per robot of `scene`, an offset of its centre after which the object moving along `witness`
/// (sampled every 1/256 of its radius about the reference point) keeps at least `target` from
/// the robot: zero for a robot it already clears, else found by pushing the centre straight away
/// from the nearest sampled pose's nearest point until it does. Empty when that does not end
/// within 100 pushes (the path wraps around the robot). Floating point: margin's upper bound
/// then verifies the moved scene exactly.
std::optional<std::vector<std::pair<double, double>>> clearing_offsets(const Scene& scene,
                                                                       const EscapeWitness& witness,
                                                                       double target);

/// The pose along `witness` (its poses and 16 points on each leg) where the object comes
/// closest to a robot of `scene` (obstacles are left out: an object resting on
/// one would always be closest there), with that gap and the element: floating point
/// throughout, for telling a user where a cage gives, never for a verdict.
CriticalOrientation tightest_pose(const Scene& scene, const EscapeWitness& witness);

}  // namespace cagecheck::detail
