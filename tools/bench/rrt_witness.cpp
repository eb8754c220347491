#include "rrt_witness.hpp"

#include "pose_checker.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagecheck::bench {

EscapeWitness witness_from_path(const Scene& scene, const std::vector<PlannedPose>& path,
                                double max_step, double max_turn) {
  EscapeWitness w;
  w.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
  double label = 0;
  ExactRotation rotation = identity_rotation();
  Point2 at = scene.reference;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const PlannedPose& a = path[i - 1];
    const PlannedPose& b = path[i];
    const double turn = b.theta - a.theta;
    const double shift = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max({1, static_cast<int>(std::ceil(std::fabs(turn) / max_turn)),
                                static_cast<int>(std::ceil(shift / max_step))});
    for (int k = 1; k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      const double theta = a.theta + f * turn;
      if (theta != label) {
        // The exact rotation nearest the planned angle, labelled with its estimate unwrapped to it.
        const ExactRotation r = rotation_near(theta, 1e-9);
        const double estimate = r.angle_estimate();
        const double next = estimate + 2 * M_PI * std::round((theta - estimate) / (2 * M_PI));
        if (r.cos != rotation.cos || r.sin != rotation.sin) {
          w.poses.push_back(WitnessPose{at, r, next});
          w.splits.push_back(0.5 * (label + next));
          rotation = r;
          label = next;
        }
      }
      const Point2 to{Rational(a.x + f * (b.x - a.x)), Rational(a.y + f * (b.y - a.y))};
      if (!(to == at)) {
        w.poses.push_back(WitnessPose{to, rotation, label});
        w.splits.push_back(std::numeric_limits<double>::quiet_NaN());
        at = to;
      }
    }
  }
  return w;
}

std::optional<EscapeWitness> rrt_escape_witness(const Scene& scene, double clearance, double budget,
                                                std::uint32_t seed) {
  const PoseChecker checker(scene, clearance);
  const RrtResult found = rrt_connect_escape(checker, budget, seed);
  if (!found.found) return std::nullopt;
  // A turn by t moves every point by at most rho t: steps of a quarter of the clearance keep the
  // staircase of turns and slides within the clearance of the planned motion.
  const double rho = std::max(checker.rho(), 1e-12);
  EscapeWitness w = witness_from_path(scene, found.path, clearance / 4, clearance / (4 * rho));
  if (!validate_witness(scene, w, scene.threshold).valid) return std::nullopt;
  return w;
}

}  // namespace cagecheck::bench
