#include "pose_checker.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::bench {
namespace {

Vec2 d(const Point2& p) {
  return Vec2{to_double(p.x), to_double(p.y)};
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double len = vx * vx + vy * vy;
  double t = len > 0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / len : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * vx, p.y - a.y - t * vy);
}

// Even-odd crossing test over all rings (outer and holes).
bool inside(const Vec2& p, const std::vector<std::vector<Vec2>>& rings) {
  bool in = false;
  for (const auto& ring : rings) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const Vec2& a = ring[i];
      const Vec2& b = ring[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
        in = !in;
    }
  }
  return in;
}

// Proper crossing of two segments (touching is free).
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& e) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, e), d3 = cross(c, e, a), d4 = cross(c, e, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

PoseChecker::PoseChecker(const Scene& scene, double clearance)
    : reference_(d(scene.reference)), clearance_(clearance) {
  auto body = [&](const Ring& ring) {
    std::vector<Vec2> out;
    for (const Point2& p : ring) {
      const Vec2 q = d(p);
      out.push_back({q.x - reference_.x, q.y - reference_.y});
      rho_ = std::max(rho_, std::hypot(out.back().x, out.back().y));
    }
    return out;
  };
  object_.push_back(body(scene.object.outer));
  for (const Ring& h : scene.object.holes) object_.push_back(body(h));
  for (const Robot& r : scene.robots) {
    robots_.push_back({d(r.center), to_double(r.radius)});
    clutter_ = std::max(clutter_, std::hypot(robots_.back().first.x - reference_.x,
                                             robots_.back().first.y - reference_.y) +
                                      robots_.back().second);
  }
  for (const Obstacle& o : scene.obstacles) {
    std::vector<Vec2> ring;
    for (const Point2& p : o.vertices) {
      ring.push_back(d(p));
      clutter_ = std::max(clutter_,
                          std::hypot(ring.back().x - reference_.x, ring.back().y - reference_.y));
    }
    obstacles_.push_back(ring);
  }
  escape_ = scene.threshold ? to_double(*scene.threshold) : clutter_ + rho_;
}

bool PoseChecker::free(double x, double y, double theta) const {
  const double c = std::cos(theta), s = std::sin(theta);
  // Robots in the object's body frame: q = R(-theta) (centre - (x, y)).
  for (const auto& [centre, r] : robots_) {
    const double dx = centre.x - x, dy = centre.y - y;
    if (std::hypot(dx, dy) > rho_ + r + clearance_) continue;
    const Vec2 q{c * dx + s * dy, -s * dx + c * dy};
    if (inside(q, object_)) return false;
    for (const auto& ring : object_) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (segment_distance(q, ring[i], ring[(i + 1) % ring.size()]) < r + clearance_)
          return false;
      }
    }
  }
  if (obstacles_.empty()) return true;
  // Obstacles: the object's rings placed in the world against each obstacle.
  std::vector<std::vector<Vec2>> placed;
  for (const auto& ring : object_) {
    std::vector<Vec2> out;
    for (const Vec2& p : ring) out.push_back({x + c * p.x - s * p.y, y + s * p.x + c * p.y});
    placed.push_back(out);
  }
  for (const auto& o : obstacles_) {
    for (const auto& ring : placed) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        for (std::size_t j = 0; j < o.size(); ++j) {
          const Vec2& a = ring[i];
          const Vec2& b = ring[(i + 1) % ring.size()];
          const Vec2& c = o[j];
          const Vec2& e = o[(j + 1) % o.size()];
          if (segments_cross(a, b, c, e)) return false;
          if (clearance_ > 0 &&
              std::min({segment_distance(a, c, e), segment_distance(b, c, e),
                        segment_distance(c, a, b), segment_distance(e, a, b)}) < clearance_) {
            return false;
          }
        }
      }
    }
    // No proper crossing: the interiors overlap iff one holds a point of the other's boundary
    // strictly inside; vertices and edge midpoints of both are tested (boundaries that only
    // touch put these points on the other's boundary, where the crossing test may go either
    // way: rounding at contact, which the baselines accept).
    auto holds_point_of = [](const std::vector<std::vector<Vec2>>& container,
                             const std::vector<Vec2>& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2& a = ring[i];
        const Vec2& b = ring[(i + 1) % ring.size()];
        if (inside(a, container) || inside(Vec2{(a.x + b.x) / 2, (a.y + b.y) / 2}, container))
          return true;
      }
      return false;
    };
    if (holds_point_of(placed, o) || holds_point_of({o}, placed.front())) return false;
  }
  return true;
}

}  // namespace cagecheck::bench
