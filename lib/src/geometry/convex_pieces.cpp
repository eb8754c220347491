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

namespace {

// The index of the lowest-leftmost point (smallest x, then smallest y).
std::size_t lowest_leftmost(const ConvexPiece& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (CGAL::compare_xy(p[i], p[best]) == CGAL::SMALLER) best = i;
  }
  return best;
}

// Whether edge direction `u` comes before `v` counter-clockwise from just past straight down:
// angles in (-pi/2, pi/2] first (x > 0, or x = 0 pointing up), then (pi/2, 3pi/2], and within a
// half by the turn from one to the other. From a convex polygon's lowest-leftmost vertex its
// edges go round in this order: the first points right (a vertex straight above or below would
// be lower-left or put interior to its left), the last, into that vertex, at most straight down.
bool comes_first(const KVector& u, const KVector& v) {
  const auto half = [](const KVector& w) {
    const CGAL::Sign x = CGAL::sign(w.x());
    return x == CGAL::POSITIVE || (x == CGAL::ZERO && CGAL::sign(w.y()) == CGAL::POSITIVE) ? 0 : 1;
  };
  const int hu = half(u), hv = half(v);
  if (hu != hv) return hu < hv;
  return CGAL::orientation(u, v) == CGAL::LEFT_TURN;
}

// The hull of every pairwise sum: for a point or a segment, where edges have no turn to merge by.
ConvexPiece hull_of_sums(const ConvexPiece& a, const ConvexPiece& b) {
  std::vector<KPoint> sums;
  sums.reserve(a.size() * b.size());
  for (const KPoint& p : a) {
    for (const KPoint& q : b) sums.push_back(p + (q - CGAL::ORIGIN));
  }
  ConvexPiece hull;
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
  return hull;  // counter-clockwise, extreme points only
}

}  // namespace

// The edges of a and b merged by direction (the classic linear construction, a + b edges instead
// of a hull of a * b points), from the sum of their lowest-leftmost vertices, which is the sum's
// own; corners where the turn is not strictly left dropped, so that only extreme points remain,
// in the order a hull of all pairwise sums gives them (tests/geometry/convex_pieces_test.cpp).
ConvexPiece convex_sum(const ConvexPiece& a, const ConvexPiece& b) {
  if (a.size() < 3 || b.size() < 3) return hull_of_sums(a, b);
  const std::size_t na = a.size(), nb = b.size();
  const std::size_t a0 = lowest_leftmost(a), b0 = lowest_leftmost(b);
  const auto corner_a = [&](std::size_t i) -> const KPoint& { return a[(a0 + i) % na]; };
  const auto corner_b = [&](std::size_t j) -> const KPoint& { return b[(b0 + j) % nb]; };
  std::vector<KPoint> chain;
  chain.reserve(na + nb);
  std::size_t i = 0, j = 0;
  while (i < na || j < nb) {
    chain.push_back(corner_a(i) + (corner_b(j) - CGAL::ORIGIN));
    if (i == na || j == nb) {  // one polygon's edges are all used: the other's follow
      (i == na ? j : i) += 1;
      continue;
    }
    const KVector ea = corner_a(i + 1) - corner_a(i);
    const KVector eb = corner_b(j + 1) - corner_b(j);
    const bool a_first = comes_first(ea, eb);
    const bool b_first = !a_first && comes_first(eb, ea);
    if (!b_first) ++i;  // both when the directions are the same: one edge of the sum
    if (!a_first) ++j;
  }
  ConvexPiece out;
  out.reserve(chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const KPoint& next = chain[(k + 1) % chain.size()];
    if (k == 0 || CGAL::orientation(out.back(), chain[k], next) == CGAL::LEFT_TURN)
      out.push_back(chain[k]);
  }
  return out;
}

}  // namespace cagecheck::detail
