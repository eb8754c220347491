#include "turn_plan.hpp"

#include "ring_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cagecheck::detail {
namespace {

struct Vec {
  double x = 0, y = 0;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
Vec rotated(Vec v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
Vec to_vec(const Point2& p) { return {to_double(p.x), to_double(p.y)}; }

double distance_to_segment(Vec p, Vec a, Vec b) {
  const Vec d = b - a, q = p - a;
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(q, d) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(q.x - t * d.x, q.y - t * d.y);
}

bool inside_ring(Vec p, const std::vector<Vec>& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec a = ring[j], b = ring[i];
    if ((a.y > p.y) != (b.y > p.y) && (cross(b - a, p - a) > 0) == (b.y > a.y)) in = !in;
  }
  return in;
}

// The object in its body frame, and the scene around the start, in doubles.
struct Model {
  std::vector<std::vector<Vec>> rings;  // outer first, then holes
  std::vector<Vec> centres;
  std::vector<double> radii;
  std::vector<std::vector<Vec>> obstacles;  // relative to the start
  double rho = 0;

  bool inside_object(Vec p) const {
    if (!inside_ring(p, rings[0])) return false;
    for (std::size_t h = 1; h < rings.size(); ++h) {
      if (inside_ring(p, rings[h])) return false;
    }
    return true;
  }
  double distance_to_object(Vec p) const {
    if (inside_object(p)) return -1;
    double best = HUGE_VAL;
    for (const auto& ring : rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) best = std::min(best, distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]));
    }
    return best;
  }
  // Clearance of the object turned by `angle` at the start: distance to the nearest robot
  // surface or obstacle (negative when they overlap). Robots and obstacles are turned back into
  // the body frame instead.
  double clearance(double angle) const {
    double c = HUGE_VAL;
    for (std::size_t i = 0; i < centres.size(); ++i) c = std::min(c, distance_to_object(rotated(centres[i], -angle)) - radii[i]);
    for (const auto& o : obstacles) {
      std::vector<Vec> turned;
      for (const Vec& v : o) turned.push_back(rotated(v, -angle));
      for (const Vec& v : turned) c = std::min(c, distance_to_object(v));
      for (const Vec& v : rings[0]) {
        if (inside_ring(v, turned)) return -1;
      }
      for (std::size_t i = 0; i < turned.size(); ++i) {
        for (const auto& ring : rings) {
          for (const Vec& v : ring) c = std::min(c, distance_to_segment(v, turned[i], turned[(i + 1) % turned.size()]));
        }
      }
    }
    return c;
  }
  // How much wider than the object, along their chord, the widest gap between angularly
  // neighbouring robots is at `angle` (positive: the object may pass between them).
  double best_gap(double angle, const std::vector<std::size_t>& order) const {
    double best = -HUGE_VAL;
    const std::size_t n = order.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = order[k], j = order[(k + 1) % n];
      const Vec d = centres[j] - centres[i];
      const double len = std::hypot(d.x, d.y);
      if (len == 0) continue;
      const Vec u = rotated(Vec{d.x / len, d.y / len}, -angle);
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const Vec& v : rings[0]) {
        lo = std::min(lo, dot(u, v));
        hi = std::max(hi, dot(u, v));
      }
      best = std::max(best, len - radii[i] - radii[j] - (hi - lo));
    }
    return best;
  }
};

Model model_of(const Scene& scene) {
  Model m;
  const PolygonWithHoles body = geom::body_frame(scene);
  std::vector<Vec> outer;
  for (const Point2& p : body.outer) outer.push_back(to_vec(p));
  m.rings.push_back(outer);
  for (const Ring& h : body.holes) {
    std::vector<Vec> ring;
    for (const Point2& p : h) ring.push_back(to_vec(p));
    m.rings.push_back(ring);
  }
  for (const Vec& v : outer) m.rho = std::max(m.rho, std::hypot(v.x, v.y));
  const Vec start = to_vec(scene.reference);
  for (const Robot& r : scene.robots) {
    m.centres.push_back(to_vec(r.center) - start);
    m.radii.push_back(to_double(r.radius));
  }
  for (const Obstacle& o : scene.obstacles) {
    std::vector<Vec> ring;
    for (const Point2& p : o.vertices) ring.push_back(to_vec(p) - start);
    m.obstacles.push_back(ring);
  }
  return m;
}

}  // namespace

std::vector<TurnPlan> plan_turns(const Scene& scene, int max_plans) {
  const Model m = model_of(scene);
  if (m.centres.size() < 2 || m.rho <= 0) return {};
  std::vector<std::size_t> order(m.centres.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::atan2(m.centres[a].y, m.centres[a].x) < std::atan2(m.centres[b].y, m.centres[b].x);
  });
  // Turn each way until the clearance runs out (or a full turn), with steps the validator's turn
  // test accepts: it needs clearance >= rho * (half the step) at both ends; plan for 0.8 of that.
  constexpr double kDegree = M_PI / 180;
  constexpr double kSample = 0.1 * kDegree;  // fine enough for passages narrower than a degree
  struct Candidate {
    double gap;
    int direction;
    double angle;
  };
  std::vector<Candidate> candidates;
  std::array<std::vector<double>, 2> turns;  // angles reached, each way
  for (int way = 0; way < 2; ++way) {
    const double sign = way == 0 ? 1 : -1;
    std::vector<double>& path = turns[static_cast<std::size_t>(way)];
    path.push_back(0);
    double angle = 0, here = m.clearance(0);
    double next_sample = kSample;
    // At most kMaxSteps turn legs each way: a tight turn needs many tiny steps, each costing a
    // clearance evaluation here and a leg for the validator; such a scene is left to the arcs.
    constexpr std::size_t kMaxSteps = 2000;
    while (angle < M_PI + kDegree && here > 0 && path.size() <= kMaxSteps) {
      double step = std::min(0.05, 1.6 * here / m.rho);
      double there = m.clearance(sign * (angle + step));
      for (int tries = 0; tries < 4 && 1.6 * there / m.rho < step; ++tries) {
        step = std::min(step, 1.6 * std::max(there, 0.0) / m.rho);
        there = m.clearance(sign * (angle + step));
      }
      if (step < 1e-5 || 1.6 * there / m.rho < step) break;
      angle += step;
      here = there;
      path.push_back(sign * angle);
      while (next_sample <= angle) {
        const double gap = m.best_gap(sign * next_sample, order);
        if (gap > 0) candidates.push_back(Candidate{gap, way, sign * next_sample});
        next_sample += kSample;
      }
    }
  }
  // The widest gaps first, at least 5 degrees apart.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.gap > b.gap; });
  std::vector<TurnPlan> plans;
  std::vector<double> chosen;
  for (const Candidate& c : candidates) {
    if (static_cast<int>(plans.size()) >= max_plans) break;
    if (std::any_of(chosen.begin(), chosen.end(), [&](double a) { return std::abs(a - c.angle) < 5 * kDegree; })) continue;
    chosen.push_back(c.angle);
    TurnPlan plan;
    for (double a : turns[static_cast<std::size_t>(c.direction)]) {
      if (std::abs(a) >= std::abs(c.angle)) break;
      plan.angles.push_back(a);
    }
    plan.angles.push_back(c.angle);
    plans.push_back(std::move(plan));
  }
  return plans;
}

}  // namespace cagecheck::detail
