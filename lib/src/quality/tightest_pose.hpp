// Where an escape squeezes through (margin's critical orientation): display figures only.
#pragma once

#include <cagecheck/quality/robustness_margin.hpp>

namespace cagecheck::detail {

/// The pose along `witness` (its poses and 16 points on each leg) where the object comes
/// closest to a robot of `scene` (obstacles are left out: an object resting on
/// one would always be closest there), with that gap and the element: floating point
/// throughout, for telling a user where a cage gives, never for a verdict.
CriticalOrientation tightest_pose(const Scene& scene, const EscapeWitness& witness);

}  // namespace cagecheck::detail
