// The sampling planner's nearest-node search (escape_planner.hpp): poses in (x, y, u),
// u = rho theta with theta in [-pi, pi), kept in balanced kd-trees of 1, 2, 4, ... poses (two of
// one size are merged and rebuilt, so adding costs O(log^2 n) amortized however the planner's
// trees grow), searched under the planner's metric |dp|^2 + (rho dtheta)^2 with dtheta the short
// way round (the angle axis wraps: a split on it bounds the far side by the nearer of its two
// ways round). The same answer as a scan of every pose, ties aside.
#pragma once

#include <cstddef>
#include <vector>

namespace cagecheck::detail {

class PoseIndex {
 public:
  explicit PoseIndex(double rho) : rho_(rho) {}

  /// Adds the next pose (its index is the number added before it); `angle` in [-pi, pi).
  void add(double x, double y, double angle);
  /// The index of the pose nearest (x, y, angle); at least one must have been added. Adds the
  /// number of poses it compared to `compared` (the work it did).
  std::size_t nearest(double x, double y, double angle, std::size_t& compared) const;

 private:
  struct Entry {
    double c[3];  // x, y, u
    std::size_t index;
  };
  using Block = std::vector<Entry>;  // a balanced kd-tree: each range's middle entry splits it
  static void build(Block& block, std::size_t lo, std::size_t hi, int depth);
  void search(const Block& block, std::size_t lo, std::size_t hi, int depth, const double q[3],
              std::size_t& best, double& best_d2, std::size_t& compared) const;
  double squared_distance(const Entry& e, const double q[3]) const;

  double rho_;
  std::size_t added_ = 0;
  std::vector<Block> blocks_;  // sizes strictly decreasing powers of two
};

}  // namespace cagecheck::detail
