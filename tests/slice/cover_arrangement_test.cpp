// Link points of a cover arrangement (slice/cover_arrangement.hpp): one free point per component,
// and every vertex that may be an isolated free point, which a link through hulls must also try
// (docs/theory.md, "Links through hulls").
#include "slice/cover_arrangement.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <set>

using namespace cagecheck::detail;

namespace {

KPoint at(long x, long y) {
  return KPoint(FT(x), FT(y));
}

}  // namespace

TEST_CASE("link points stand for every component once", "[arrangement]") {
  // A square ring: the hole and the outside are two components.
  std::vector<BoundarySegment> ring;
  append_piece_boundary(ConvexPiece{at(0, 0), at(4, 0), at(4, 1), at(0, 1)}, ring);
  append_piece_boundary(ConvexPiece{at(3, 0), at(4, 0), at(4, 4), at(3, 4)}, ring);
  append_piece_boundary(ConvexPiece{at(0, 3), at(4, 3), at(4, 4), at(0, 4)}, ring);
  append_piece_boundary(ConvexPiece{at(0, 0), at(1, 0), at(1, 4), at(0, 4)}, ring);
  const CoverArrangement g(ring);
  REQUIRE(g.component_count() == 2);
  const LinkPoints points = g.link_points();
  std::set<std::size_t> found;
  for (const KPoint& p : points.components) {
    const auto c = g.component_at(p);
    REQUIRE(c);
    found.insert(*c);
  }
  CHECK(points.components.size() == 2);
  CHECK(found.size() == 2);
  // No segment at all: the plane, one component.
  CHECK(CoverArrangement(std::vector<BoundarySegment>{}).link_points().components.size() == 1);
}

TEST_CASE("a point where three convex regions meet without covering it is tried", "[arrangement]") {
  // Three triangles with a corner at the origin, each spanning 150 degrees of directions from
  // it, turned 120 degrees apart: every direction is covered, every edge at the origin lies
  // inside another triangle, and the origin itself in none: an isolated free point.
  // Directions (rational, near 0, 150, 120, 270, 240, 30 degrees) times 8.
  const auto triangle = [](KPoint u, KPoint v) { return ConvexPiece{at(0, 0), u, v}; };
  std::vector<BoundarySegment> s;
  append_piece_boundary(triangle(at(8, 0), at(-7, 4)), s);   // 0 and about 150 degrees
  append_piece_boundary(triangle(at(-4, 7), at(0, -8)), s);  // about 120 and 270 degrees
  append_piece_boundary(triangle(at(-4, -7), at(7, 4)), s);  // about 240 and 30 degrees
  const CoverArrangement g(s);
  CHECK_FALSE(g.component_at(at(0, 0)).has_value());  // isolated: no component holds it
  CHECK(g.in_covered_closure(at(0, 0)));              // on the covered regions' closure
  const LinkPoints points = g.link_points();
  bool origin = false;
  for (const KPoint& p : points.isolated) origin = origin || p == at(0, 0);
  CHECK(origin);
}

TEST_CASE("triangles sharing corners and edges: every label is point-in-triangle's",
          "[arrangement]") {
  // Corners on a 7 x 7 lattice, so that many segments share an end, are collinear, or overlap
  // (the sweep's intersections of segments that share an end only are skipped: they can add
  // nothing). Sample points on the half lattice hit corners, edges and faces.
  std::mt19937 random(20261225);
  std::uniform_int_distribution<long> coordinate(0, 6);
  const auto orient = [](const KPoint& a, const KPoint& b, const KPoint& c) {
    return CGAL::orientation(a, b, c);
  };
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<ConvexPiece> triangles;
    while (triangles.size() < 6) {
      ConvexPiece t{at(coordinate(random), coordinate(random)),
                    at(coordinate(random), coordinate(random)),
                    at(coordinate(random), coordinate(random))};
      const CGAL::Orientation o = orient(t[0], t[1], t[2]);
      if (o == CGAL::COLLINEAR) continue;
      if (o == CGAL::CLOCKWISE) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }
    std::vector<BoundarySegment> segments;
    for (const ConvexPiece& t : triangles) append_piece_boundary(t, segments);
    const CoverArrangement g(segments);
    for (long i = -1; i <= 13; ++i) {
      for (long j = -1; j <= 13; ++j) {
        const KPoint p(FT(i) / 2, FT(j) / 2);
        bool inside = false;
        bool closed = false;
        for (const ConvexPiece& t : triangles) {
          const int strictly = (orient(t[0], t[1], p) == CGAL::LEFT_TURN) +
                               (orient(t[1], t[2], p) == CGAL::LEFT_TURN) +
                               (orient(t[2], t[0], p) == CGAL::LEFT_TURN);
          const int weakly = (orient(t[0], t[1], p) != CGAL::RIGHT_TURN) +
                             (orient(t[1], t[2], p) != CGAL::RIGHT_TURN) +
                             (orient(t[2], t[0], p) != CGAL::RIGHT_TURN);
          inside = inside || strictly == 3;
          closed = closed || weakly == 3;
        }
        INFO("trial " << trial << ", point (" << i << "/2, " << j << "/2)");
        CHECK(g.in_covered_closure(p) == closed);
        if (inside) CHECK_FALSE(g.component_at(p).has_value());
        if (!closed) CHECK(g.component_at(p).has_value());
      }
    }
  }
}

TEST_CASE("corners a hair across or short of another region's side: labels stay exact",
          "[arrangement]") {
  // The sweep skips pairs of segments that certainly do not meet, judged in intervals on the
  // points' enclosures; pairs that cross or miss by less than the enclosures' width must still
  // reach the exact test. T is the triangle (0,0), (4,0), (0,4); U has a corner at (2 + s, 2 + s)
  // for s = -e (across T's long side: its sides cross it a hair from (2, 2)) or s = +e (short of
  // it), e from 2^-20 (many doubles wide) to 2^-80 (below the doubles' resolution at 2).
  const auto point = [](const FT& x, const FT& y) { return KPoint(x, y); };
  const auto orient = [](const KPoint& a, const KPoint& b, const KPoint& c) {
    return CGAL::orientation(a, b, c);
  };
  const auto in_closed = [&](const ConvexPiece& t, const KPoint& p) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (orient(t[k], t[(k + 1) % t.size()], p) == CGAL::RIGHT_TURN) return false;
    }
    return true;
  };
  for (int bits : {20, 40, 52, 60, 80}) {
    for (int sign : {-1, 1}) {
      const FT e = FT(sign) * FT(mpq_class(1) / (mpq_class(1) << bits));
      const ConvexPiece t{at(0, 0), at(4, 0), at(0, 4)};
      const ConvexPiece u{point(2 + e, 2 + e), at(6, 2), at(6, 6), at(2, 6)};
      std::vector<BoundarySegment> segments;
      append_piece_boundary(t, segments);
      append_piece_boundary(u, segments);
      const CoverArrangement g(segments);
      // Points about the corner at steps of e / 4: in both, one, or neither.
      for (int i = -8; i <= 8; ++i) {
        for (int j = -8; j <= 8; ++j) {
          const FT step = (e < 0 ? -e : e) / 4;
          const KPoint p = point(2 + i * step, 2 + j * step);
          INFO("e = " << sign << " * 2^-" << bits << ", point 2 + (" << i << ", " << j
                      << ") e / 4");
          const bool closed = in_closed(t, p) || in_closed(u, p);
          CHECK(g.in_covered_closure(p) == closed);
          if (!closed) CHECK(g.component_at(p).has_value());
        }
      }
      // The free components: the outside, and for s = +e nothing else (the gap between T's side
      // and U's corner joins the outside).
      CHECK(g.component_count() == 1);
    }
  }
}
