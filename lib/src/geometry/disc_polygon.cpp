// Inscribed and circumscribed rational polygons of a disc (docs/theory.md, "Configuration space and
// slices").
#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cagecheck {
namespace {

// The polygon on rational unit directions in strict counter-clockwise order, consecutive ones
// less than a half turn apart: corners r u (Inscribed), or the meeting points of the tangents at
// consecutive directions u, v, r (u + v) / (1 + u.v), on their bisector at distance r / cos(half
// the angle between them) (Circumscribed).
Ring polygon_on(const Rational& radius, const std::vector<Point2>& directions, DiscBound bound) {
  Ring ring;
  ring.reserve(directions.size());
  for (std::size_t k = 0; k < directions.size(); ++k) {
    const Point2& u = directions[k];
    if (bound == DiscBound::Inscribed) {
      ring.push_back(Point2{radius * u.x, radius * u.y});
    } else {
      const Point2& v = directions[(k + 1) % directions.size()];
      const Rational scale = radius / (1 + u.x * v.x + u.y * v.y);
      ring.push_back(Point2{scale * (u.x + v.x), scale * (u.y + v.y)});
    }
  }
  return ring;
}

// (The corner count is DiscDirections' to check: every polygon is drawn from one.)
void check_radius(const Rational& radius) {
  if (radius <= 0) throw std::invalid_argument("disc_polygon: radius must be positive");
}

// Unit directions near 2 pi k / m, each within a quarter of the spacing: they stay in strict
// angular order, so the polygon is convex and counter-clockwise.
std::vector<ExactRotation> spread_directions(int vertices) {
  const double spacing = 2 * M_PI / vertices;
  std::vector<ExactRotation> directions;
  directions.reserve(vertices);
  for (int k = 0; k < vertices; ++k)
    directions.push_back(rotation_near(spacing * k, std::min(0.1, 0.25 * spacing)));
  return directions;
}

double turn_of(const ExactRotation& u) {
  const double a = u.angle_estimate();
  const double wrapped = std::fmod(a, 2 * M_PI);
  return wrapped < 0 ? wrapped + 2 * M_PI : wrapped;
}

}  // namespace

DiscDirections::DiscDirections(int corners) : vertices(corners) {
  if (corners < 4) throw std::invalid_argument("disc_polygon: at least 4 vertices");
  spread = spread_directions(corners);
}

Ring disc_polygon(const Rational& radius, int vertices, DiscBound bound) {
  return disc_polygon(radius, DiscDirections(vertices), bound);
}

Ring disc_polygon(const Rational& radius, int vertices, DiscBound bound,
                  const std::vector<double>& facing) {
  return disc_polygon(radius, DiscDirections(vertices), bound, facing);
}

Ring disc_polygon(const Rational& radius, const DiscDirections& spread, DiscBound bound,
                  const std::vector<double>& facing) {
  check_radius(radius);
  if (facing.empty()) {
    std::vector<Point2> directions;
    for (const ExactRotation& u : spread.spread) directions.push_back({u.cos, u.sin});
    return polygon_on(radius, directions, bound);
  }
  // Every direction by its angle in [0, 2 pi): the angles are known to far better than the
  // 1e-7 that separates the ones kept, so their order is the exact counter-clockwise order.
  std::vector<std::pair<double, ExactRotation>> all;
  for (const ExactRotation& u : spread.spread) all.emplace_back(turn_of(u), u);
  for (double a : facing) {
    if (!std::isfinite(a)) throw std::invalid_argument("disc_polygon: direction is not finite");
    const ExactRotation u = rotation_near(a, 1e-8);
    all.emplace_back(turn_of(u), u);
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Point2> directions;
  double last = -1;
  for (const auto& [angle, u] : all) {
    if (!directions.empty() && angle - last < 1e-7) continue;
    directions.push_back({u.cos, u.sin});
    last = angle;
  }
  // Across 2 pi: the spread directions start at angle 0 exactly, so a facing direction just
  // below 2 pi is the one to drop.
  if (directions.size() > 4 && 2 * M_PI - last < 1e-7) directions.pop_back();
  return polygon_on(radius, directions, bound);
}

}  // namespace cagecheck
