// A sampling planner for escapes that no straight slide or single turn finds: RRT-Connect in
// SE(2) (two trees, from the start and from poses beyond the escape radius, each grown towards
// random samples and then greedily towards the other's newest node), in floating point over the
// FloatModel. Only a plan: its path becomes witness legs that the independent validator checks
// exactly (docs/theory.md, "Sampled escapes first"). Deterministic: its own random stream, and a
// budget counted in clearance evaluations, not seconds.
#pragma once

#include "closure/float_model.hpp"
#include "closure/pose_index.hpp"
#include "slice/deadline.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace cagecheck::detail {

/// A pose of a plan: the reference point relative to the start, and the object's angle
/// (unwrapped along a path).
struct PlannedPose {
  double x = 0;
  double y = 0;
  double theta = 0;
};

class EscapePlanner {
 public:
  /// `escape_radius`: a pose whose reference point lies farther than this from the start ends an
  /// escape (the goal poses lie a little beyond it); `margin` > 0: the clearance every planned
  /// pose and motion keeps from every robot and obstacle (floating point).
  EscapePlanner(FloatModel model, double escape_radius, double margin, std::uint64_t seed = 1);

  /// Grows the trees by up to `evaluations` more clearance evaluations' worth of work (a later call
  /// goes on from where this one stopped). The path from the start to a goal pose once the trees
  /// meet, shortcut; every later call returns the same path.
  /// `margin`, when given, replaces the margin for this and later calls; it may only shrink (the
  /// trees' poses and motions keep the old one, so they keep the new one too).
  std::optional<std::vector<PlannedPose>> grow(std::int64_t evaluations, const Deadline& deadline,
                                               std::optional<double> margin = std::nullopt);

  /// The object's clearance at `pose` (negative: overlap). The search itself measures it only up
  /// to a quarter of rho, which is all its tests need.
  double clearance(const PlannedPose& pose) const;
  double margin() const { return margin_; }
  double rho() const { return model_.rho; }
  /// Work spent so far, in clearance evaluations (nearest-node searches counted too).
  std::int64_t spent() const { return spent_; }

 private:
  struct Node {
    PlannedPose pose;
    int parent = -1;
    double clearance = 0;
  };
  struct Tree {
    std::vector<Node> nodes;
    PoseIndex index;
    void add(const Node& n);  // to both, the index by the angle in [-pi, pi)
  };
  enum class Step { Trapped, Advanced, Reached };

  double uniform();  // in [0, 1)
  PlannedPose sample();
  double distance(const PlannedPose& a, const PlannedPose& b) const;
  std::size_t nearest(const Tree& tree, const PlannedPose& q);
  double evaluate(const PlannedPose& p);
  bool motion_free(const PlannedPose& a, double ca, const PlannedPose& b, double cb, int depth);
  Step extend(Tree& tree, const PlannedPose& target);
  void add_goal();
  std::vector<PlannedPose> path_between(std::size_t start_node, std::size_t goal_node) const;
  std::vector<PlannedPose> shortcut(std::vector<PlannedPose> path);

  FloatModel model_;
  double escape_radius_;
  double margin_;
  double range_;
  double cap_;
  std::uint64_t state_;
  std::int64_t spent_ = 0;
  std::size_t compared_ = 0;  // nearest-node comparisons not yet counted in spent_
  std::int64_t budget_ = 0;
  Tree start_tree_;
  Tree goal_tree_;
  std::optional<std::vector<PlannedPose>> found_;
};

}  // namespace cagecheck::detail
