// Inscribed and circumscribed rational polygons of a disc (docs/theory.md, "Configuration space and
// slices").
#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <cmath>
#include <stdexcept>

namespace cagecheck {

Ring disc_polygon(const Rational& radius, int vertices, DiscBound bound) {
  if (vertices < 4) throw std::invalid_argument("disc_polygon: at least 4 vertices");
  if (radius <= 0) throw std::invalid_argument("disc_polygon: radius must be positive");
  // Unit directions near 2 pi k / m, each within a quarter of the spacing: they stay in strict
  // angular order, so the polygon is convex and counter-clockwise.
  const double spacing = 2 * M_PI / vertices;
  std::vector<Point2> directions;
  directions.reserve(vertices);
  for (int k = 0; k < vertices; ++k) {
    const ExactRotation u = rotation_near(spacing * k, std::min(0.1, 0.25 * spacing));
    directions.push_back(Point2{u.cos, u.sin});
  }
  Ring ring;
  ring.reserve(vertices);
  for (int k = 0; k < vertices; ++k) {
    const Point2& u = directions[k];
    if (bound == DiscBound::Inscribed) {
      ring.push_back(Point2{radius * u.x, radius * u.y});
    } else {
      // Meeting point of the tangents at u and v: r (u + v) / (1 + u.v), on the bisector at
      // distance r / cos(half the angle between them).
      const Point2& v = directions[(k + 1) % vertices];
      const Rational scale = radius / (1 + u.x * v.x + u.y * v.y);
      ring.push_back(Point2{scale * (u.x + v.x), scale * (u.y + v.y)});
    }
  }
  return ring;
}

}  // namespace cagecheck
