// The paper's decentralized neighbour-pair test (docs/theory.md, "The paper's decentralized test";
// the paper's section 5, steps (A) and (B)), computed per robot from what a robot has on board.
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// `sampled`: a neighbour pair is closed when the two robots' C-obstacles intersect at every
/// sample orientation (every `dtheta_degrees`); `min_width`: the orientation-free gap rule,
/// closed when |c_j - c_i| < r_i + r_j + w, w the largest radius of a disc about the origin inside
/// A + (-A) (the object's minimum width when it is convex).
enum class DecentralVariant { Sampled, MinWidth };

struct DecentralOptions {
  DecentralVariant variant = DecentralVariant::Sampled;
  double dtheta_degrees = 1.0;  ///< sampled variant: spacing of the sample orientations
  /// Sampled variant: decide clear samples with certified interval arithmetic first and the
  /// rest with rationals. The answers are the same either way (exact decisions); false decides
  /// every sample with rationals alone, slower, to check the filter against.
  bool interval_filter = true;
};

/// What one robot sees (the paper's assumptions 2 and 3): the number of robots, the object's
/// shape and reference point at its current pose, its own pose and its two angular neighbours'.
struct RobotView {
  std::size_t team_size = 0;
  Robot self;
  Robot predecessor;
  Robot successor;
};

/// One neighbour pair (robot, its successor in polar order about the reference point).
struct PairResult {
  std::size_t robot = 0;      ///< index in the scene's robots
  std::size_t successor = 0;  ///< index in the scene's robots
  bool closed = false;
  /// Sampled variant: the sample orientations (radians, relative to the file's pose) at which the
  /// two C-obstacles do not intersect.
  std::vector<double> open_orientations;
};

/// One robot's decision.
struct RobotResult {
  std::size_t robot = 0;
  bool clear_of_object = false;  ///< (A): the object's pose does not penetrate this robot
  PairResult pair;               ///< (B) with its successor
};

/// One assumption of the paper's test (its section 5 presumes a closed chain of robots around the
/// object and knows nothing of obstacles), checked exactly on the scene. Where one fails, the
/// test's answer carries no meaning: `decentral` says so and `crosscheck` counts such scenes apart.
struct DecentralPrecondition {
  std::string name;  ///< "three-robots", "surrounding", "no-robot-in-hole", "no-obstacles"
  bool met = false;
  std::string reason;  ///< what fails (or holds), in words
};

/// The four preconditions, in that order.
std::vector<DecentralPrecondition> decentral_preconditions(const Scene& scene);

struct DecentralReport {
  DecentralVariant variant = DecentralVariant::Sampled;
  double dtheta_degrees = 1.0;
  std::vector<std::size_t> polar_order;  ///< robot indices by polar angle about the reference
  std::vector<RobotResult> robots;       ///< in polar order
  bool closed = false;                   ///< every (A) holds and every pair is closed
  double min_width = 0.0;                ///< w (display only; decisions are exact)
  std::vector<DecentralPrecondition> preconditions;  ///< the paper's assumptions, checked
  bool preconditions_met() const {
    for (const DecentralPrecondition& p : preconditions) {
      if (!p.met) return false;
    }
    return true;
  }
  double seconds = 0.0;
};

/// The test for one robot, from its view only. Build one NeighbourPairTest per object and reuse it.
class NeighbourPairTest {
 public:
  /// Precomputes A + (-A) for the object (body frame, reference at the origin).
  explicit NeighbourPairTest(const Scene& scene, const DecentralOptions& options);
  ~NeighbourPairTest();
  NeighbourPairTest(const NeighbourPairTest&) = delete;
  NeighbourPairTest& operator=(const NeighbourPairTest&) = delete;

  /// Robot `view.self`'s conditions (A) and (B) (with its successor).
  RobotResult evaluate(const RobotView& view) const;
  double min_width() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The whole team: robots ordered by polar angle about the reference point, each evaluating its
/// own view. Fewer than two robots never close.
DecentralReport decentralized_test(const Scene& scene, const DecentralOptions& options = {});

/// The same with `test` built already for the scene's object at its pose (and `options`): the
/// team's robots may be anywhere (a caging region tries one robot at many places).
DecentralReport decentralized_test(const Scene& scene, const NeighbourPairTest& test,
                                   const DecentralOptions& options);

}  // namespace cagecheck
