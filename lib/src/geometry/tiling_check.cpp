#include "geometry/tiling_check.hpp"

#include "geometry/convex_overlap.hpp"
#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <set>

namespace cagecheck::detail {
namespace {

using Key = std::pair<Rational, Rational>;

using Box = geom::BoundingBox;

bool boxes_meet(const Box& a, const Box& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

// Proper crossing: the open segments cross at one point interior to both.
// Each orientation is evaluated only while the answer is still open: most pairs fail on the first
// or second.
bool properly_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // The crossing point lies in both segments' boxes.
  if (std::max(c.x, d.x) < std::min(a.x, b.x) || std::min(c.x, d.x) > std::max(a.x, b.x) ||
      std::max(c.y, d.y) < std::min(a.y, b.y) || std::min(c.y, d.y) > std::max(a.y, b.y))
    return false;
  const int c_side = geom::orientation(a, b, c);
  if (c_side == 0 || geom::orientation(a, b, d) != -c_side) return false;
  const int a_side = geom::orientation(c, d, a);
  return a_side != 0 && geom::orientation(c, d, b) == -a_side;
}

// Each triangle on its own: three corners, counter-clockwise with positive area, corners at
// polygon vertices, centroid inside. Adds twice its area to `twice_area` and its box to `boxes`.
std::string triangle_problem(const PolygonWithHoles& polygon, const std::set<Key>& corners,
                             const std::vector<Ring>& triangles, Rational& twice_area,
                             std::vector<Box>& boxes) {
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Ring& t = triangles[k];
    const std::string which = "triangle " + std::to_string(k);
    if (t.size() != 3) return which + " does not have 3 corners";
    const Rational a = geom::twice_signed_area(t);
    if (a <= 0) return which + " is not counter-clockwise with positive area";
    twice_area += a;
    for (const Point2& p : t) {
      if (!corners.count({p.x, p.y})) return which + " has a corner that is not a polygon vertex";
    }
    const Point2 centroid{(t[0].x + t[1].x + t[2].x) / 3, (t[0].y + t[1].y + t[2].y) / 3};
    if (geom::side_of_polygon(centroid, polygon) != geom::Side::Inside)
      return which + " lies outside the polygon";
    boxes.push_back(geom::bounding_box(t));
  }
  return {};
}

// Pairwise tests, restricted to overlapping bounding boxes by sorting on x.
std::string overlap_problem(const std::vector<Ring>& triangles, const std::vector<Box>& boxes) {
  std::vector<std::size_t> order(triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t u, std::size_t v) { return boxes[u].xmin < boxes[v].xmin; });
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size() && boxes[order[j]].xmin <= boxes[order[i]].xmax;
         ++j) {
      const std::size_t u = order[i];
      const std::size_t v = order[j];
      if (boxes_meet(boxes[u], boxes[v]) && convex_interiors_overlap(triangles[u], triangles[v])) {
        return "triangles " + std::to_string(u) + " and " + std::to_string(v) + " overlap";
      }
    }
  }
  return {};
}

using Edge = std::pair<Point2, Point2>;

// Polygon vertices and edges against triangles (the triangle then lies inside the polygon: its
// interior meets no boundary, and its centroid is inside). Vertices and edges are sorted on x so
// that each triangle meets only those in its x-range.
std::string boundary_problem(const std::vector<Ring>& triangles, const std::vector<Box>& boxes,
                             std::vector<Point2> vertices, std::vector<Edge> edges) {
  std::sort(vertices.begin(), vertices.end(),
            [](const Point2& u, const Point2& v) { return u.x < v.x; });
  std::sort(edges.begin(), edges.end(), [](const Edge& u, const Edge& v) {
    return std::min(u.first.x, u.second.x) < std::min(v.first.x, v.second.x);
  });
  Rational widest = 0;
  for (const auto& [p, q] : edges) widest = std::max(widest, Rational(abs(p.x - q.x)));
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Ring& t = triangles[k];
    const Box& b = boxes[k];
    auto v = std::lower_bound(vertices.begin(), vertices.end(), b.xmin,
                              [](const Point2& u, const Rational& x) { return u.x < x; });
    for (; v != vertices.end() && v->x <= b.xmax; ++v) {
      if (v->y < b.ymin || v->y > b.ymax) continue;
      if (*v == t[0] || *v == t[1] || *v == t[2]) continue;
      if (geom::side_of_ring(*v, t) != geom::Side::Outside)
        return "triangle " + std::to_string(k) + " contains a polygon vertex";
    }
    const Rational from = b.xmin - widest;
    auto e = std::lower_bound(
        edges.begin(), edges.end(), from,
        [](const Edge& u, const Rational& x) { return std::min(u.first.x, u.second.x) < x; });
    for (; e != edges.end() && std::min(e->first.x, e->second.x) <= b.xmax; ++e) {
      if (std::max(e->first.x, e->second.x) < b.xmin) continue;
      if (std::max(e->first.y, e->second.y) < b.ymin) continue;
      if (std::min(e->first.y, e->second.y) > b.ymax) continue;
      for (int i = 0; i < 3; ++i) {
        if (properly_cross(t[i], t[(i + 1) % 3], e->first, e->second))
          return "triangle " + std::to_string(k) + " crosses the polygon boundary";
      }
    }
  }
  return {};
}

}  // namespace

std::string tiling_problem(const PolygonWithHoles& polygon, const std::vector<Ring>& triangles) {
  std::vector<const Ring*> rings{&polygon.outer};
  for (const Ring& h : polygon.holes) rings.push_back(&h);
  std::set<Key> corners;
  std::vector<Point2> vertices;
  std::vector<Edge> edges;
  Rational polygon_twice_area = 0;
  for (const Ring* r : rings) {
    for (const Point2& p : *r) {
      corners.insert({p.x, p.y});
      vertices.push_back(p);
    }
    for (std::size_t i = 0; i < r->size(); ++i)
      edges.emplace_back((*r)[i], (*r)[(i + 1) % r->size()]);
    polygon_twice_area += geom::twice_signed_area(geom::oriented(*r, r == &polygon.outer));
  }
  Rational sum = 0;
  std::vector<Box> boxes;
  if (std::string p = triangle_problem(polygon, corners, triangles, sum, boxes); !p.empty())
    return p;
  if (sum != polygon_twice_area) return "the triangles' areas do not add up to the polygon's";
  if (std::string p = overlap_problem(triangles, boxes); !p.empty()) return p;
  return boundary_problem(triangles, boxes, std::move(vertices), std::move(edges));
}

}  // namespace cagecheck::detail
