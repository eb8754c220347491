// Inner and outer polygons of regions bounded by elliptical arcs (docs/theory.md, "Arcs"),
// checked against exact membership: a circle, an ellipse turned by 30 degrees (whose axes
// involve sqrt(3) and whose radii SVG scales up by an irrational factor) and a circular segment
// whose centre is irrational. Membership reduces to the sign of a + b sqrt(q), decided exactly.
#include <cagecheck/geometry/curved_region.hpp>
#include <cagecheck/io/svg_path.hpp>

#include <catch2/catch.hpp>

#include "geometry/elliptical_arc.hpp"
#include "geometry/rational_interval.hpp"
#include "geometry/ring_geometry.hpp"

#include <functional>

using namespace cagecheck;

namespace {

using Membership = std::function<bool(const Point2&)>;

// The sign of a + b sqrt(q), q >= 0, exactly.
int sign_with_root(const Rational& a, const Rational& b, const Rational& q) {
  const int sa = sgn(a), sb = sgn(b);
  if (sb == 0 || q == 0) return sa;
  if (sa == 0 || sa == sb) return sa == 0 ? sb : sa;
  // Opposite signs: compare a^2 with b^2 q.
  const int c = cmp(a * a, b * b * q);
  return c > 0 ? sa : c < 0 ? sb : 0;
}

CurvedRegion parsed(const char* path) {
  auto r = parse_svg_path(path);
  REQUIRE(std::holds_alternative<CurvedRegion>(r));
  return std::get<CurvedRegion>(r);
}

RegionBounds bounds(const CurvedRegion& region, const Rational& tolerance) {
  auto r = region_bounds(region, tolerance);
  if (auto* p = std::get_if<RegionBoundsProblem>(&r)) FAIL(p->message);
  return std::get<RegionBounds>(r);
}

// Grid points in the inner polygon are in the region, those strictly outside the outer one are
// not (an irregular offset keeps points off edges by the grid's regularity).
void check_containment(const RegionBounds& b, const Membership& member, const Rational& lo,
                       const Rational& hi) {
  const int n = 89;
  int inner_hits = 0, outer_misses = 0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Point2 p{lo + (hi - lo) * Rational(i, n) + Rational(1, 10007),
                     lo + (hi - lo) * Rational(j, n) + Rational(1, 7001)};
      INFO("point " << to_double(p.x) << ", " << to_double(p.y));
      if (geom::side_of_polygon(p, b.inner) != geom::Side::Outside) {
        ++inner_hits;
        CHECK(member(p));
      }
      if (geom::side_of_polygon(p, b.outer) == geom::Side::Outside) {
        ++outer_misses;
        CHECK_FALSE(member(p));
      }
    }
  }
  CHECK(inner_hits > 100);
  CHECK(outer_misses > 100);
}

std::vector<Point2> vertices(const RegionBounds& b) {
  std::vector<Point2> out = b.inner.outer;
  out.insert(out.end(), b.outer.outer.begin(), b.outer.outer.end());
  return out;
}

}  // namespace

TEST_CASE("the polygons of a circle drawn as two arcs lie inside and around it", "[curves][arcs]") {
  const CurvedRegion region = parsed("M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z");
  const Membership in_disc = [](const Point2& p) { return p.x * p.x + p.y * p.y <= 1; };
  for (const Rational& tolerance : {Rational(1, 10), Rational(1, 1000)}) {
    INFO("tolerance " << to_double(tolerance));
    const RegionBounds b = bounds(region, tolerance);
    check_containment(b, in_disc, -2, 2);
    // Every vertex within the tolerance of the circle: (1 - t)^2 <= |v|^2 <= (1 + t)^2.
    for (const Point2& v : vertices(b)) {
      const Rational r2 = v.x * v.x + v.y * v.y;
      CHECK(r2 >= (1 - tolerance) * (1 - tolerance));
      CHECK(r2 <= (1 + tolerance) * (1 + tolerance));
    }
  }
}

TEST_CASE("a turned ellipse whose radii SVG scales up is bounded on both sides", "[curves][arcs]") {
  // Radii 1/2 and 1/4 turned by 30 degrees cannot reach from (1, 0) to (-1, 0): SVG scales them
  // by sqrt(7) and centres the ellipse at the origin. Its points x satisfy
  // 4 (x.e1)^2 + 16 (x.e2)^2 = 7 with e1 = (sqrt 3 / 2, 1 / 2), e2 = (-1 / 2, sqrt 3 / 2), that is
  // 7 x^2 + 13 y^2 - 6 sqrt(3) x y = 7.
  const CurvedRegion region = parsed("M 1 0 A 0.5 0.25 30 0 1 -1 0 A 0.5 0.25 30 0 1 1 0 Z");
  const Membership inside = [](const Point2& p) {
    return sign_with_root(7 * p.x * p.x + 13 * p.y * p.y - 7, -6 * p.x * p.y, 3) <= 0;
  };
  const RegionBounds b = bounds(region, Rational(1, 200));
  check_containment(b, inside, -2, 2);
  CHECK(b.pieces >= 8);
}

TEST_CASE("a circular segment with an irrational centre is bounded on both sides",
          "[curves][arcs]") {
  // The arc of radius 5 from (0, 0) to (1, 2) (small, counter-clockwise) has its centre at
  // (1/2 - sqrt 19, 1 + sqrt(19) / 2), to the left of the chord; the segment is the part of the
  // disc right of it, the line back closing it.
  const CurvedRegion region = parsed("M 0 0 A 5 5 0 0 1 1 2 Z");
  const Membership in_segment = [](const Point2& p) {
    // |p - c|^2 <= 25 with c = (1/2 - s, 1 + s/2), s = sqrt 19:
    // (p.x - 1/2)^2 + (p.y - 1)^2 + 19 + 19/4 - 25 + s (2 (p.x - 1/2) - (p.y - 1)) <= 0.
    const Rational u = p.x - Rational(1, 2), w = p.y - 1;
    const bool in_disc =
        sign_with_root(u * u + w * w + 19 + Rational(19, 4) - 25, 2 * u - w, 19) <= 0;
    return in_disc && geom::orientation(Point2{0, 0}, Point2{1, 2}, p) <= 0;
  };
  for (const Rational& tolerance : {Rational(1, 50), Rational(1, 5000)}) {
    INFO("tolerance " << to_double(tolerance));
    const RegionBounds b = bounds(region, tolerance);
    check_containment(b, in_segment, Rational(-1, 2), Rational(5, 2));
  }
}

TEST_CASE("an arc's pieces cover it in its direction and sweep", "[curves][arcs]") {
  // The four arcs through (1, 0) and (0, 1) with radius 1 (centres (0, 0) and (1, 1)): the
  // large ones need more pieces than the small ones at the same limit.
  const Point2 from{1, 0}, to{0, 1};
  std::size_t small = 0, large = 0;
  for (const bool large_arc : {false, true}) {
    for (const bool sweep : {false, true}) {
      auto r = detail::arc_pieces(from, to, EllipticalArc{1, 1, 0, large_arc, sweep},
                                  Rational(1, 100), 10000);
      REQUIRE(std::holds_alternative<std::vector<detail::FlatPiece>>(r));
      const auto& pieces = std::get<std::vector<detail::FlatPiece>>(r);
      CHECK(pieces.front().start == from);
      (large_arc ? large : small) = pieces.size();
      // Every piece start within a grid cell of the circle about the arc's centre: (0, 0) when
      // the arc turns counter-clockwise and is small, or clockwise and large.
      const Point2 centre = (large_arc != sweep) ? Point2{0, 0} : Point2{1, 1};
      for (const auto& piece : pieces) {
        const Rational dx = piece.start.x - centre.x, dy = piece.start.y - centre.y;
        const Rational r2 = dx * dx + dy * dy;
        CHECK(r2 >= Rational(99, 100) * Rational(99, 100));
        CHECK(r2 <= Rational(101, 100) * Rational(101, 100));
      }
    }
  }
  CHECK(large > 2 * small);
}

TEST_CASE("the path reader keeps arcs in SVG's endpoint form", "[curves][arcs]") {
  const CurvedRegion r = parsed("M 0 0 a -2 3 15 1 0 4 0 A 0 1 0 0 0 2 -1 a1 1 0 011 1z");
  const auto& s = r.curves[0].segments;
  REQUIRE(s.size() == 4);
  REQUIRE(s[0].arc);
  CHECK(*s[0].arc == EllipticalArc{2, 3, 15, true, false});  // radii taken absolutely
  CHECK(s[0].control == std::vector<Point2>{{0, 0}, {4, 0}});
  CHECK_FALSE(s[1].arc);  // a zero radius: a line
  REQUIRE(s[2].arc);      // flags without separators: "011 1" is 0, 1, 1 1
  CHECK(*s[2].arc == EllipticalArc{1, 1, 0, false, true});
  CHECK(s[2].control.back() == Point2{3, 0});
  auto bad = parse_svg_path("M 0 0 A 1 1 0 2 0 1 1 Z");
  REQUIRE(std::holds_alternative<SvgPathProblem>(bad));
  CHECK(std::get<SvgPathProblem>(bad).message == "expected an arc flag (0 or 1), found '2'");
  CHECK(std::get<SvgPathProblem>(bad).offset == 14);
}

TEST_CASE("cosines of rational degrees are bounded tightly", "[curves][arcs]") {
  const auto c30 = detail::cos_degrees(30, 128);
  REQUIRE(c30);
  // cos 30 = sqrt(3) / 2: lo^2 <= 3/4 <= hi^2, and the interval is narrow.
  CHECK(c30->lo * c30->lo <= Rational(3, 4));
  CHECK(c30->hi * c30->hi >= Rational(3, 4));
  CHECK(c30->hi - c30->lo < Rational(1, 1000000000));
  const auto s210 = detail::sin_degrees(-150, 128);  // sin(-150) = -1/2
  REQUIRE(s210);
  CHECK(s210->lo <= Rational(-1, 2));
  CHECK(s210->hi >= Rational(-1, 2));
  CHECK(detail::cos_degrees(-270, 64)->is_exact());
}
