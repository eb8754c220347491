#include "closure/pose_index.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {

void PoseIndex::add(double x, double y, double angle) {
  blocks_.push_back(Block{Entry{{x, y, rho_ * angle}, added_++}});
  // Two blocks of one size become one of twice the size, rebuilt balanced.
  while (blocks_.size() >= 2 && blocks_.back().size() == blocks_[blocks_.size() - 2].size()) {
    Block last = std::move(blocks_.back());
    blocks_.pop_back();
    Block& merged = blocks_.back();
    merged.insert(merged.end(), last.begin(), last.end());
    build(merged, 0, merged.size(), 0);
  }
}

void PoseIndex::build(Block& block, std::size_t lo, std::size_t hi, int depth) {
  if (hi - lo <= 1) return;
  const std::size_t mid = lo + (hi - lo) / 2;
  const int axis = depth % 3;
  std::nth_element(block.begin() + static_cast<std::ptrdiff_t>(lo),
                   block.begin() + static_cast<std::ptrdiff_t>(mid),
                   block.begin() + static_cast<std::ptrdiff_t>(hi),
                   [axis](const Entry& a, const Entry& b) { return a.c[axis] < b.c[axis]; });
  build(block, lo, mid, depth + 1);
  build(block, mid + 1, hi, depth + 1);
}

double PoseIndex::squared_distance(const Entry& e, const double q[3]) const {
  const double dx = e.c[0] - q[0], dy = e.c[1] - q[1];
  const double period = 2 * M_PI * rho_;
  double du = std::fabs(e.c[2] - q[2]);
  if (du > period / 2) du = period - du;
  return dx * dx + dy * dy + du * du;
}

std::size_t PoseIndex::nearest(double x, double y, double angle, std::size_t& compared) const {
  const double q[3] = {x, y, rho_ * angle};
  std::size_t best = 0;
  double best_d2 = INFINITY;
  for (const Block& block : blocks_) search(block, 0, block.size(), 0, q, best, best_d2, compared);
  return best;
}

// The near side of each split first; the far side only when the split's bound on its distance
// is below the best so far. On the angle axis (u in [-h, h), h = pi rho) the far half is also
// reached the other way round, from the interval's end.
void PoseIndex::search(const Block& block, std::size_t lo, std::size_t hi, int depth,
                       const double q[3], std::size_t& best, double& best_d2,
                       std::size_t& compared) const {
  while (lo < hi) {
    ++compared;
    const std::size_t mid = lo + (hi - lo) / 2;
    const Entry& e = block[mid];
    const double d2 = squared_distance(e, q);
    if (d2 < best_d2 || (d2 == best_d2 && e.index < best)) {
      best_d2 = d2;
      best = e.index;
    }
    const int axis = depth % 3;
    const double diff = q[axis] - e.c[axis];
    double bound = std::fabs(diff);
    if (axis == 2) {
      const double h = M_PI * rho_;
      bound = std::max(0.0, std::min(bound, diff < 0 ? q[2] + h : h - q[2]));
    }
    const bool left_near = diff < 0;
    if (bound * bound <= best_d2) {
      if (left_near) {
        search(block, mid + 1, hi, depth + 1, q, best, best_d2, compared);
      } else {
        search(block, lo, mid, depth + 1, q, best, best_d2, compared);
      }
    }
    if (left_near) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
    ++depth;
  }
}

}  // namespace cagecheck::detail
