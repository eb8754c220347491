#include "closure/planned_witness.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {
namespace {

// The share of the clearances a step's turn and translation may use (below).
constexpr double kShare = 0.9;

// A pose of the plan as witness pose: the position snapped to multiples of 2^grid_exponent
// (short exact numbers, which the validator's exact arithmetic handles far faster than the full
// doubles), the exact rotation near its angle, labelled by label_near.
WitnessPose exact_pose(const Scene& scene, const PlannedPose& p, int grid_exponent,
                       double tolerance) {
  const auto snapped = [&](double v) {
    return Rational(std::ldexp(std::round(std::ldexp(v, -grid_exponent)), grid_exponent));
  };
  const ExactRotation r = rotation_near(p.theta, tolerance);
  return WitnessPose{Point2{scene.reference.x + snapped(p.x), scene.reference.y + snapped(p.y)}, r,
                     label_near(r, p.theta)};
}

}  // namespace

double label_near(const ExactRotation& rotation, double theta) {
  const double estimate = rotation.angle_estimate();
  return estimate + 2 * M_PI * std::round((theta - estimate) / (2 * M_PI));
}

// Per step from the planned pose (p, theta) (clearance ca) to the one a share dt further,
// (p', theta'): the object turns in place at p to theta' (clearance cb there), then translates to
// p' (clearance cn, the next planned pose's). The validator's turn rule holds when rho times the
// turn is at most ca + cb, the turn split in that proportion (each end's epsilon within its
// clearance); the translation moves every point |p' - p|, so it stays clear when that is less
// than cb + cn. Each is asked with a tenth to spare; where one fails, the step is halved.
std::optional<EscapeWitness> witness_from_plan(const Scene& scene, const EscapePlanner& planner,
                                               const std::vector<PlannedPose>& path,
                                               std::size_t max_poses, const Deadline& deadline) {
  const double rho = planner.rho();
  // Rotations and positions off the plan by at most a hundredth of the margin (the steps keep
  // far more than that to spare).
  const double tolerance = std::clamp(1e-2 * planner.margin() / std::max(rho, 1e-300), 1e-15, 1e-4);
  int grid_exponent = 0;
  std::frexp(1e-2 * planner.margin(), &grid_exponent);
  grid_exponent -= 1;  // 2^grid_exponent < a hundredth of the margin
  EscapeWitness w;
  w.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
  for (std::size_t i = 1; i < path.size(); ++i) {
    const PlannedPose& a = path[i - 1];
    const PlannedPose& b = path[i];
    const auto at = [&](double t) {
      return PlannedPose{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                         a.theta + t * (b.theta - a.theta)};
    };
    const double turn = rho * std::fabs(b.theta - a.theta);
    const double shift = std::hypot(b.x - a.x, b.y - a.y);
    double t = 0;
    double ca = planner.clearance(a);
    while (t < 1) {
      deadline.check();
      if (!(ca > 0)) return std::nullopt;
      const PlannedPose here = at(t);
      double dt = turn > 0 ? std::min(1 - t, 1.6 * kShare * ca / turn) : 1 - t;
      double cb = 0, cn = 0;
      for (int halvings = 0;; ++halvings) {
        if (halvings == 30) return std::nullopt;
        const PlannedPose there = at(t + dt);
        cb = planner.clearance(PlannedPose{here.x, here.y, there.theta});
        cn = planner.clearance(there);
        if (turn * dt <= kShare * (ca + cb) && shift * dt <= kShare * (cb + cn)) break;
        dt /= 2;
      }
      t = dt >= 1 - t ? 1 : t + dt;
      const WitnessPose next = exact_pose(scene, at(t), grid_exponent, tolerance);
      const WitnessPose& last = w.poses.back();
      if (next.rotation.cos != last.rotation.cos || next.rotation.sin != last.rotation.sin) {
        w.splits.push_back(last.theta + ca / (ca + cb) * (next.theta - last.theta));
        w.poses.push_back(WitnessPose{last.position, next.rotation, next.theta});
      }
      w.splits.push_back(std::nan(""));
      w.poses.push_back(WitnessPose{next.position, w.poses.back().rotation, w.poses.back().theta});
      if (w.poses.size() > max_poses) return std::nullopt;
      ca = cn;
    }
  }
  return w;
}

}  // namespace cagecheck::detail
