// Where an escape squeezes past the robots: display figures and the directions of margin's
// clearing moves, floating point throughout.
#include "quality/tightest_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cagecheck::detail {
namespace {

struct P {
  double x, y;
};

// Every edge of a set of closed rings, as point pairs.
using Edges = std::vector<std::pair<P, P>>;

Edges ring_edges(const std::vector<std::vector<P>>& rings) {
  Edges out;
  for (const auto& r : rings) {
    for (std::size_t i = 0; i < r.size(); ++i) out.emplace_back(r[i], r[(i + 1) % r.size()]);
  }
  return out;
}

// The nearest point of the edges to p, and its distance.
std::pair<double, P> nearest_on_edges(P p, const Edges& edges) {
  std::pair<double, P> best{std::numeric_limits<double>::infinity(), p};
  for (const auto& [a, b] : edges) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double t =
        len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const P q{a.x + t * dx, a.y + t * dy};
    const double d = std::hypot(p.x - q.x, p.y - q.y);
    if (d < best.first) best = {d, q};
  }
  return best;
}

class Gaps {
 public:
  explicit Gaps(const Scene& scene) : scene_(scene) {
    const auto ring = [&](const Ring& r) {
      std::vector<P> out;
      for (const Point2& p : r)
        out.push_back({to_double(p.x - scene.reference.x), to_double(p.y - scene.reference.y)});
      return out;
    };
    body_.push_back(ring(scene.object.outer));
    for (const Ring& h : scene.object.holes) body_.push_back(ring(h));
  }

  // Each robot's gap to the object at the pose (reference at (x, y), turned by theta), with the
  // direction from the object's nearest point to the robot's centre.
  void at(double x, double y, double theta, std::vector<RobotApproach>& closest) const {
    const double c = std::cos(theta), s = std::sin(theta);
    std::vector<std::vector<P>> placed;
    for (const auto& r : body_) {
      std::vector<P> out;
      for (const P& p : r) out.push_back({x + c * p.x - s * p.y, y + s * p.x + c * p.y});
      placed.push_back(out);
    }
    const Edges object = ring_edges(placed);
    for (std::size_t i = 0; i < scene_.robots.size(); ++i) {
      const Robot& r = scene_.robots[i];
      const P centre{to_double(r.center.x), to_double(r.center.y)};
      const auto [distance, nearest] = nearest_on_edges(centre, object);
      const double gap = distance - to_double(r.radius);
      if (gap < closest[i].gap) {
        closest[i] = RobotApproach{gap, centre.x - nearest.x, centre.y - nearest.y, theta};
      }
    }
  }

 private:
  const Scene& scene_;
  std::vector<std::vector<P>> body_;  // the object about its reference point, at the file's pose
};

}  // namespace

std::vector<RobotApproach> closest_approaches(const Scene& scene, const EscapeWitness& witness) {
  const Gaps gaps(scene);
  std::vector<RobotApproach> closest(
      scene.robots.size(), RobotApproach{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0});
  const auto& poses = witness.poses;
  constexpr int kPerLeg = 16;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const int points = i + 1 < poses.size() ? kPerLeg : 1;
    for (int k = 0; k < points; ++k) {
      const double t = static_cast<double>(k) / kPerLeg;
      const WitnessPose& a = poses[i];
      const WitnessPose& b = i + 1 < poses.size() ? poses[i + 1] : a;
      const double x = (1 - t) * to_double(a.position.x) + t * to_double(b.position.x);
      const double y = (1 - t) * to_double(a.position.y) + t * to_double(b.position.y);
      gaps.at(x, y, (1 - t) * a.theta + t * b.theta, closest);
    }
  }
  return closest;
}

CriticalOrientation tightest_pose(const Scene& scene, const EscapeWitness& witness) {
  CriticalOrientation out;
  out.clearance = std::numeric_limits<double>::infinity();
  const std::vector<RobotApproach> closest = closest_approaches(scene, witness);
  for (std::size_t i = 0; i < closest.size(); ++i) {
    if (closest[i].gap < out.clearance) {
      out.clearance = closest[i].gap;
      out.element = "robots[" + std::to_string(i) + "]";
      out.theta = std::fmod(std::fmod(closest[i].theta, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    }
  }
  return out;
}

}  // namespace cagecheck::detail
