// Where an escape squeezes past the robots: display figures and the directions of margin's
// clearing moves, floating point throughout.
#include "quality/tightest_pose.hpp"

#include "closure/float_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cagecheck::detail {
namespace {

using P = Vec2;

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

// The object's rings about its reference point, at the file's pose: outer first, then holes.
std::vector<std::vector<P>> body_rings(const Scene& scene) {
  const auto ring = [&](const Ring& r) {
    std::vector<P> out;
    for (const Point2& p : r)
      out.push_back({to_double(p.x - scene.reference.x), to_double(p.y - scene.reference.y)});
    return out;
  };
  std::vector<std::vector<P>> out{ring(scene.object.outer)};
  for (const Ring& h : scene.object.holes) out.push_back(ring(h));
  return out;
}

class Gaps {
 public:
  explicit Gaps(const Scene& scene) : scene_(scene), body_(body_rings(scene)) {}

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

namespace {

// The object at each pose along a witness, for the distance from a point to the swept object:
// its poses and enough points on each leg that neighbours are at most `spacing` apart (every
// point of the object moves at most that far between them), `spacing` in units of the object's
// radius about its reference point.
class SweptObject {
 public:
  SweptObject(const Scene& scene, const EscapeWitness& witness, double spacing_in_rho) {
    body_ = body_rings(scene);
    for (const P& p : body_.front()) rho_ = std::max(rho_, std::hypot(p.x, p.y));
    const double spacing = spacing_in_rho * rho_;
    const auto& poses = witness.poses;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const WitnessPose& a = poses[i];
      const WitnessPose& b = i + 1 < poses.size() ? poses[i + 1] : a;
      const double ax = to_double(a.position.x), ay = to_double(a.position.y);
      const double bx = to_double(b.position.x), by = to_double(b.position.y);
      const double length = std::hypot(bx - ax, by - ay) + rho_ * std::fabs(b.theta - a.theta);
      const int n = i + 1 < poses.size()
                        ? std::clamp(static_cast<int>(std::ceil(length / spacing)), 1, 100000)
                        : 1;
      for (int k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) / n;
        samples_.push_back(
            {ax + t * (bx - ax), ay + t * (by - ay), (1 - t) * a.theta + t * b.theta});
      }
    }
  }

  double rho() const { return rho_; }

  // The signed distance from p to the object at the nearest of the samples within `near` of p
  // (negative inside it), and the unit direction in which it grows fastest there.
  std::pair<double, P> distance(P p, double near) const {
    std::pair<double, P> best{std::numeric_limits<double>::infinity(), P{0, 0}};
    for (const Sample& s : samples_) {
      if (std::hypot(p.x - s.x, p.y - s.y) > near + rho_) continue;
      // p in the body frame of this pose
      const double c = std::cos(s.theta), sn = std::sin(s.theta);
      const P q{c * (p.x - s.x) + sn * (p.y - s.y), -sn * (p.x - s.x) + c * (p.y - s.y)};
      const auto [d, nearest] = nearest_on_edges(q, edges());
      if (!(d < std::fabs(best.first))) continue;
      const bool inside = inside_body(q);
      P u{q.x - nearest.x, q.y - nearest.y};
      const double len = std::hypot(u.x, u.y);
      if (!(len > 0)) continue;
      u = {u.x / len, u.y / len};
      if (inside) u = {-u.x, -u.y};
      best = {inside ? -d : d, P{c * u.x - sn * u.y, sn * u.x + c * u.y}};  // back to the world
    }
    return best;
  }

 private:
  struct Sample {
    double x, y, theta;
  };
  const Edges& edges() const {
    if (edges_.empty()) edges_ = ring_edges(body_);
    return edges_;
  }
  // Inside the outer ring and no hole (the rings' crossings, even-odd).
  bool inside_body(P q) const {
    bool in = false;
    for (const auto& r : body_) in = in != inside_ring(q, r);
    return in;
  }

  std::vector<std::vector<P>> body_;
  mutable Edges edges_;
  std::vector<Sample> samples_;
  double rho_ = 0;
};

}  // namespace

std::optional<std::vector<std::pair<double, double>>> clearing_offsets(const Scene& scene,
                                                                       const EscapeWitness& witness,
                                                                       double target) {
  const SweptObject swept(scene, witness, 1.0 / 256);
  std::vector<std::pair<double, double>> out;
  for (const Robot& r : scene.robots) {
    const double radius = to_double(r.radius);
    const P centre{to_double(r.center.x), to_double(r.center.y)};
    P c = centre;
    bool clear = false;
    for (int step = 0; step < 100 && !clear; ++step) {
      const auto [d, u] = swept.distance(c, radius + target);
      const double gap = d - radius;
      if (gap >= target) {
        clear = true;
        break;
      }
      const double push = target - gap + 1e-12 * swept.rho();
      c = {c.x + push * u.x, c.y + push * u.y};
    }
    if (!clear) return std::nullopt;
    out.emplace_back(c.x - centre.x, c.y - centre.y);
  }
  return out;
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
