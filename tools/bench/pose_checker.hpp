// The baselines' collision test (issue 7): does the object at pose (x, y, theta) overlap a robot
// or an obstacle? Floating point, with the true discs (no polygons): what a motion planner or a
// grid flood fill would use. It decides nothing in cagecheck; `tests/pose_checker_test.cpp`
// checks it against the exact test away from contact.
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck::bench {

struct Vec2 {
  double x = 0;
  double y = 0;
};

class PoseChecker {
 public:
  /// `clearance` >= 0: poses closer than this to a robot or obstacle count as blocked, so that a
  /// path planned with it can become a witness the exact validator accepts (rrt_witness.hpp).
  explicit PoseChecker(const Scene& scene, double clearance = 0);

  /// The object with its reference point at (x, y), turned by theta about it: interiors of the
  /// object and of every robot and obstacle are disjoint (touching counts as free, within
  /// rounding), and with a clearance, farther apart than it.
  bool free(double x, double y, double theta) const;

  Vec2 start() const { return reference_; }
  /// The object's radius about its reference point.
  double rho() const { return rho_; }
  /// The radius about the start holding every robot and obstacle (the validator's M).
  double clutter_radius() const { return clutter_; }
  /// The escape distance the baselines aim for: the scene's threshold, or M + rho with none
  /// (from there the object translates away freely), as the witness validator does.
  double escape_radius() const { return escape_; }

 private:
  std::vector<std::vector<Vec2>> object_;  // body frame (reference at the origin): outer, holes
  std::vector<std::vector<Vec2>> obstacles_;
  std::vector<std::pair<Vec2, double>> robots_;
  Vec2 reference_;
  double rho_ = 0;
  double clutter_ = 0;
  double escape_ = 0;
  double clearance_ = 0;
};

}  // namespace cagecheck::bench
