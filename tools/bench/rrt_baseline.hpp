// The motion-planner baseline (issue 7): OMPL's RRT-Connect in SE(2) searching for an escape
// path of the object, with the PoseChecker as its state validity test (OMPL checks motions by
// sampling states along them at a fixed resolution).
#pragma once

#include "pose_checker.hpp"

#include <cstdint>
#include <vector>

namespace cagecheck::bench {

/// One state of a planned path: the reference point's position and the object's angle.
struct PlannedPose {
  double x = 0;
  double y = 0;
  double theta = 0;
};

struct RrtResult {
  bool found = false;             ///< a path to a pose beyond the escape radius, within the budget
  double seconds = 0;             ///< time to the first path, or the budget spent
  std::vector<PlannedPose> path;  ///< found: the path's states, from the start (angles unwrapped)
};

/// One RRT-Connect run with OMPL's random seed `seed` and `budget` seconds. The goal is the
/// region beyond the escape radius (sampled on a circle just outside it, every orientation).
RrtResult rrt_connect_escape(const PoseChecker& checker, double budget, std::uint32_t seed);

}  // namespace cagecheck::bench
