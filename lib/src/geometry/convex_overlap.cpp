#include "geometry/convex_overlap.hpp"

#include "geometry/ring_geometry.hpp"

#include <algorithm>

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

bool strictly_convex_ccw(const Ring& ring) {
  if (ring.size() < 3) return false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (geom::orientation(ring[i], ring[(i + 1) % ring.size()], ring[(i + 2) % ring.size()]) <= 0)
      return false;
  }
  return true;
}

bool convex_strictly_inside(const Ring& inner, const Ring& outer) {
  for (const Point2& p : inner) {
    for (std::size_t i = 0; i < outer.size(); ++i) {
      if (geom::orientation(outer[i], outer[(i + 1) % outer.size()], p) <= 0) return false;
    }
  }
  return true;
}

bool convex_strictly_apart(const Ring& a, const Ring& b) {
  const auto separates = [](const Ring& edges, const Ring& points) {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const bool all_outside = std::all_of(points.begin(), points.end(), [&](const Point2& p) {
        return geom::orientation(edges[i], edges[(i + 1) % edges.size()], p) < 0;
      });
      if (all_outside) return true;
    }
    return false;
  };
  return separates(a, b) || separates(b, a);
}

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
