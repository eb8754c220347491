#include "geometry/convex_overlap.hpp"

#include "geometry/ring_geometry.hpp"

namespace cagecheck::detail {
namespace {

// All of b lies weakly to the right of some edge line of a.
bool some_edge_separates(const Ring& a, const Ring& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Point2& p = a[i];
    const Point2& q = a[(i + 1) % a.size()];
    bool separates = true;
    for (const Point2& v : b) {
      if (geom::orientation(p, q, v) > 0) {
        separates = false;
        break;
      }
    }
    if (separates) return true;
  }
  return false;
}

}  // namespace

bool convex_interiors_overlap(const Ring& a, const Ring& b) {
  return !some_edge_separates(a, b) && !some_edge_separates(b, a);
}

Rational squared_distance_to_triangle(const Point2& p, const Ring& triangle) {
  if (geom::side_of_ring(p, triangle) != geom::Side::Outside) return Rational(0);
  Rational best = geom::squared_distance_to_segment(p, triangle[0], triangle[1]);
  for (std::size_t i = 1; i < triangle.size(); ++i) {
    const Rational d =
        geom::squared_distance_to_segment(p, triangle[i], triangle[(i + 1) % triangle.size()]);
    if (d < best) best = d;
  }
  return best;
}

Ring placed(const Ring& body_triangle, const ExactRotation& rotation, const Point2& position) {
  Ring world;
  for (const Point2& v : body_triangle) {
    const Point2 r = rotation.apply(v);
    world.push_back(Point2{position.x + r.x, position.y + r.y});
  }
  return world;
}

std::vector<Ring> placed(const std::vector<Ring>& body_triangles, const ExactRotation& rotation,
                         const Point2& position) {
  std::vector<Ring> out;
  out.reserve(body_triangles.size());
  for (const Ring& t : body_triangles) out.push_back(placed(t, rotation, position));
  return out;
}

}  // namespace cagecheck::detail
