#include "quality/tightest_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cagecheck::detail {
namespace {

struct P {
  double x, y;
};

double segment_distance(P p, P a, P b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

// Every edge of a set of closed rings, as point pairs.
using Edges = std::vector<std::pair<P, P>>;

Edges ring_edges(const std::vector<std::vector<P>>& rings) {
  Edges out;
  for (const auto& r : rings) {
    for (std::size_t i = 0; i < r.size(); ++i) out.emplace_back(r[i], r[(i + 1) % r.size()]);
  }
  return out;
}

double point_to_edges(P p, const Edges& edges) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : edges) d = std::min(d, segment_distance(p, a, b));
  return d;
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

  // The least gap at the pose (reference at (x, y), turned by theta), and what it is to.
  std::pair<double, std::string> at(double x, double y, double theta) const {
    const double c = std::cos(theta), s = std::sin(theta);
    std::vector<std::vector<P>> placed;
    for (const auto& r : body_) {
      std::vector<P> out;
      for (const P& p : r) out.push_back({x + c * p.x - s * p.y, y + s * p.x + c * p.y});
      placed.push_back(out);
    }
    const Edges object = ring_edges(placed);
    std::pair<double, std::string> best{std::numeric_limits<double>::infinity(), ""};
    for (std::size_t i = 0; i < scene_.robots.size(); ++i) {
      const Robot& r = scene_.robots[i];
      const double gap = point_to_edges({to_double(r.center.x), to_double(r.center.y)}, object) -
                         to_double(r.radius);
      if (gap < best.first) best = {gap, "robots[" + std::to_string(i) + "]"};
    }
    return best;
  }

 private:
  const Scene& scene_;
  std::vector<std::vector<P>> body_;  // the object about its reference point, at the file's pose
};

}  // namespace

CriticalOrientation tightest_pose(const Scene& scene, const EscapeWitness& witness) {
  const Gaps gaps(scene);
  CriticalOrientation out;
  out.clearance = std::numeric_limits<double>::infinity();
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
      const double theta = (1 - t) * a.theta + t * b.theta;
      const auto [gap, element] = gaps.at(x, y, theta);
      if (gap < out.clearance) {
        out.clearance = gap;
        out.element = element;
        out.theta = std::fmod(std::fmod(theta, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
      }
    }
  }
  return out;
}

}  // namespace cagecheck::detail
