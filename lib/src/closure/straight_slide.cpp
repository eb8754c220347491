#include "closure/straight_slide.hpp"

#include "closure/float_model.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {
namespace {

constexpr int kEvenDirections = 64;
// Edge directions of the longest edges only: a finely curved object has hundreds of nearly
// parallel edges, and the plan must stay cheap beside the slice it may save.
constexpr std::size_t kEdgeDirections = 128;

// Clearance of the object swept along u by `length`, computed no further than needed to tell
// that it is at most `enough_below` (the caller rejects it then).
double sweep_clearance(const FloatModel& m, Vec u, double length, double enough_below) {
  double c = HUGE_VAL;
  const Vec back = -length * u;
  auto object_distance = [&](Vec a, Vec b) {
    double d = HUGE_VAL;
    for (const auto& ring : m.rings) {
      for (std::size_t i = 0; i < ring.size(); ++i)
        d = std::min(d, segment_distance(a, b, ring[i], ring[(i + 1) % ring.size()]));
    }
    return d;
  };
  for (std::size_t i = 0; i < m.centres.size() && c > enough_below; ++i) {
    const Vec p = m.centres[i];
    // A robot whose path, relative to the object, passes farther than rho from the reference
    // point (sideways or behind) keeps at least that much clearance: no edge tests needed.
    const double along = dot(p, u), aside = std::abs(cross(u, p));
    const double far = along >= 0 ? aside : std::hypot(p.x, p.y);
    if (far - m.radii[i] > m.rho) {
      c = std::min(c, far - m.radii[i] - m.rho);
      continue;
    }
    c = std::min(c, object_distance(p, p + back) - m.radii[i]);
  }
  for (const auto& o : m.obstacles) {
    if (c <= enough_below) break;
    for (const Vec& w : o) c = std::min(c, object_distance(w, w + back));
    for (const Vec& v : m.rings[0]) {
      for (std::size_t i = 0; i < o.size(); ++i)
        c = std::min(c, segment_distance(v, v - back, o[i], o[(i + 1) % o.size()]));
    }
  }
  return c;
}

std::vector<double> candidate_angles(const FloatModel& m) {
  std::vector<double> angles;
  for (int k = 0; k < kEvenDirections; ++k) angles.push_back(2 * M_PI * k / kEvenDirections);
  struct Edge {
    double length, angle;
  };
  std::vector<Edge> edges;
  for (const auto& ring : m.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec d = ring[(i + 1) % ring.size()] - ring[i];
      edges.push_back({std::hypot(d.x, d.y), std::atan2(d.y, d.x)});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& a, const Edge& b) { return a.length > b.length; });
  if (edges.size() > kEdgeDirections) edges.resize(kEdgeDirections);
  for (const Edge& e : edges) {
    angles.push_back(e.angle);
    angles.push_back(e.angle + M_PI);
  }
  std::vector<double> robots;
  for (const Vec& c : m.centres) {
    if (c.x != 0 || c.y != 0) robots.push_back(std::atan2(c.y, c.x));
  }
  std::sort(robots.begin(), robots.end());
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const double a = robots[k],
                 b = k + 1 < robots.size() ? robots[k + 1] : robots.front() + 2 * M_PI;
    angles.push_back(robots.size() == 1 ? a + M_PI : 0.5 * (a + b));
  }
  return angles;
}

}  // namespace

std::vector<SlidePlan> plan_slides(const Scene& scene, double angle, double length, int max_plans) {
  // Everything in the turned object's body frame: robots and obstacles turned back by `angle`,
  // and each direction found turned forward again.
  FloatModel m = float_model_of(scene);
  for (Vec& c : m.centres) c = rotated(c, -angle);
  for (auto& o : m.obstacles) {
    for (Vec& v : o) v = rotated(v, -angle);
  }
  std::vector<SlidePlan> plans;
  for (const double a : candidate_angles(m)) {
    const Vec u{std::cos(a), std::sin(a)};
    const double c = sweep_clearance(m, u, length, 0.0);
    const Vec world = rotated(u, angle);
    if (c > 0) plans.push_back(SlidePlan{world.x, world.y, c});
  }
  std::sort(plans.begin(), plans.end(),
            [](const SlidePlan& a, const SlidePlan& b) { return a.clearance > b.clearance; });
  if (plans.size() > static_cast<std::size_t>(max_plans))
    plans.resize(static_cast<std::size_t>(max_plans));
  return plans;
}

}  // namespace cagecheck::detail
