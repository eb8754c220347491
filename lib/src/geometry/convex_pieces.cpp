#include "geometry/convex_pieces.hpp"

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include "geometry/ring_geometry.hpp"

#include <iterator>
#include <map>
#include <stdexcept>

namespace cagecheck::detail {

std::vector<Ring> triangulate(const PolygonWithHoles& polygon) {
  using Polygon = CGAL::Polygon_2<Kernel>;
  const auto outer_points = to_kernel(polygon.outer);
  CGAL::Polygon_with_holes_2<Kernel> pwh(Polygon(outer_points.begin(), outer_points.end()));
  for (const Ring& hole : polygon.holes) {
    const auto hole_points = to_kernel(hole);
    pwh.add_hole(Polygon(hole_points.begin(), hole_points.end()));
  }
  std::vector<Polygon> triangles;
  CGAL::Polygon_triangulation_decomposition_2<Kernel> decompose;
  decompose(pwh, std::back_inserter(triangles));
  std::vector<Ring> out;
  out.reserve(triangles.size());
  for (Polygon& t : triangles) {
    if (t.is_clockwise_oriented()) t.reverse_orientation();
    Ring ring;
    for (const KPoint& p : t.vertices()) ring.push_back(to_point(p));
    out.push_back(std::move(ring));
  }
  if (out.empty())
    throw std::logic_error("triangulate: no triangles for a polygon of nonzero area");
  return out;
}

namespace {

struct LessPoint {
  bool operator()(const Point2& a, const Point2& b) const {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  }
};
using DirectedEdge = std::pair<Point2, Point2>;
struct LessEdge {
  bool operator()(const DirectedEdge& a, const DirectedEdge& b) const {
    const LessPoint less;
    if (less(a.first, b.first)) return true;
    if (less(b.first, a.first)) return false;
    return less(a.second, b.second);
  }
};

}  // namespace

std::vector<Ring> merged_convex(const std::vector<Ring>& triangles) {
  std::vector<Ring> pieces = triangles;
  std::vector<char> alive(pieces.size(), 1);
  std::map<DirectedEdge, std::size_t, LessEdge> owner;
  auto claim = [&](std::size_t i) {
    const Ring& r = pieces[i];
    for (std::size_t k = 0; k < r.size(); ++k) owner[{r[k], r[(k + 1) % r.size()]}] = i;
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) claim(i);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    bool merged = true;
    while (alive[i] && merged) {
      merged = false;
      const Ring& a = pieces[i];
      for (std::size_t k = 0; k < a.size() && !merged; ++k) {
        const Point2& p = a[k];
        const Point2& q = a[(k + 1) % a.size()];
        const auto twin = owner.find({q, p});
        if (twin == owner.end() || twin->second == i || !alive[twin->second]) continue;
        const std::size_t j = twin->second;
        const Ring& b = pieces[j];
        std::size_t m = 0;  // b[m] = q, b[m + 1] = p
        while (m < b.size() && !(b[m] == q && b[(m + 1) % b.size()] == p)) ++m;
        if (m == b.size()) continue;  // not b's edge any more (cannot happen: edges are released)
        const Point2& before_p = a[(k + a.size() - 1) % a.size()];
        const Point2& after_p = b[(m + 2) % b.size()];
        const Point2& before_q = b[(m + b.size() - 1) % b.size()];
        const Point2& after_q = a[(k + 2) % a.size()];
        // Both pieces are convex, so only the edge's ends can turn reflex.
        if (geom::orientation(before_p, p, after_p) < 0 ||
            geom::orientation(before_q, q, after_q) < 0)
          continue;
        // p, b's vertices after p up to q, then a's vertices after q back to p.
        Ring joined{p};
        for (std::size_t t = (m + 2) % b.size(); t != m; t = (t + 1) % b.size())
          joined.push_back(b[t]);
        joined.push_back(q);
        for (std::size_t t = (k + 2) % a.size(); t != k; t = (t + 1) % a.size())
          joined.push_back(a[t]);
        Ring convex;  // without vertices left collinear (at p or q)
        for (std::size_t t = 0; t < joined.size(); ++t) {
          const Point2& prev = joined[(t + joined.size() - 1) % joined.size()];
          const Point2& next = joined[(t + 1) % joined.size()];
          if (geom::orientation(prev, joined[t], next) != 0) convex.push_back(joined[t]);
        }
        // Release both pieces' edges (some vanish with dropped vertices), then claim the new one's.
        for (const Ring* r : {&a, &b}) {
          for (std::size_t t = 0; t < r->size(); ++t)
            owner.erase({(*r)[t], (*r)[(t + 1) % r->size()]});
        }
        alive[j] = 0;
        pieces[i] = std::move(convex);
        claim(i);
        merged = true;
      }
    }
  }
  std::vector<Ring> out;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (alive[i]) out.push_back(std::move(pieces[i]));
  }
  return out;
}

ConvexPiece convex_sum(const ConvexPiece& a, const ConvexPiece& b) {
  std::vector<KPoint> sums;
  sums.reserve(a.size() * b.size());
  for (const KPoint& p : a) {
    for (const KPoint& q : b) sums.push_back(p + (q - CGAL::ORIGIN));
  }
  ConvexPiece hull;
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
  return hull;  // counter-clockwise, extreme points only
}

}  // namespace cagecheck::detail
