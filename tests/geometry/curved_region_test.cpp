// Inner and outer polygons of curved regions (docs/theory.md, "Curved outlines"), checked against
// exact membership in regions whose curves are graphs of polynomials: a parabola (a quadratic
// Bezier curve) and y = x^3 (a cubic one).
#include <cagecheck/geometry/curved_region.hpp>
#include <cagecheck/io/svg_path.hpp>

#include <catch2/catch.hpp>

#include "geometry/ring_geometry.hpp"

#include <cmath>
#include <functional>

using namespace cagecheck;

namespace {

using Membership = std::function<bool(const Point2&)>;  // the closed region, exactly

CurvedRegion parsed(const char* path) {
  auto r = parse_svg_path(path);
  REQUIRE(std::holds_alternative<CurvedRegion>(r));
  return std::get<CurvedRegion>(r);
}

// 0 <= y <= 1 - x^2 (the Bezier curve from (-1, 0) through control (0, 2) to (1, 0) is the
// parabola y = 1 - x^2 for x in [-1, 1]).
bool under_parabola(const Point2& p) {
  return p.y >= 0 && p.y <= 1 - p.x * p.x && p.x >= -1 && p.x <= 1;
}

// 0 <= x <= 1, 0 <= y <= x^3: the cubic with controls (0,0), (1/3,0), (2/3,0), (1,1) is (t, t^3).
bool under_cubic(const Point2& p) {
  return p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= p.x * p.x * p.x;
}

CurvedRegion cubic_region() {
  CurveSegment curve{{{0, 0}, {Rational(1, 3), 0}, {Rational(2, 3), 0}, {1, 1}}};
  return CurvedRegion{
      {ClosedCurve{{curve, CurveSegment{{{1, 1}, {1, 0}}}, CurveSegment{{{1, 0}, {0, 0}}}}}}};
}

// Every point of a grid over the box, with an irregular offset so that no point sits on a
// polygon's edge by the grid's own regularity: a point in the inner polygon (closed) is in the
// region; a point strictly outside the outer one is not.
void check_containment(const RegionBounds& b, const Membership& member, const Rational& x0,
                       const Rational& y0, const Rational& x1, const Rational& y1) {
  const int n = 97;
  int inner_hits = 0, outer_misses = 0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Point2 p{x0 + (x1 - x0) * Rational(i * 7919 % (n + 1), n) + Rational(1, 10007),
                     y0 + (y1 - y0) * Rational(j, n) + Rational(1, 7001)};
      if (geom::side_of_polygon(p, b.inner) != geom::Side::Outside) {
        ++inner_hits;
        INFO("inner point " << to_double(p.x) << ", " << to_double(p.y));
        CHECK(member(p));
      }
      if (geom::side_of_polygon(p, b.outer) == geom::Side::Outside) {
        ++outer_misses;
        INFO("point outside the outer polygon " << to_double(p.x) << ", " << to_double(p.y));
        CHECK_FALSE(member(p));
      }
    }
  }
  CHECK(inner_hits > 100);  // the checks saw both polygons
  CHECK(outer_misses > 100);
}

// Every vertex of both polygons is within the tolerance of the boundary (sampled densely in
// floating point: a check of the tolerance, not of soundness).
void check_tolerance(const RegionBounds& b, const CurvedRegion& region, double tolerance) {
  std::vector<std::pair<double, double>> samples;
  for (const ClosedCurve& c : region.curves)
    for (const CurveSegment& s : c.segments)
      for (int k = 0; k <= 4000; ++k) {
        const Point2 p = point_at(s, Rational(k, 4000));
        samples.emplace_back(to_double(p.x), to_double(p.y));
      }
  const auto check_ring = [&](const Ring& ring) {
    for (const Point2& v : ring) {
      double best = 1e300;
      for (const auto& [x, y] : samples)
        best = std::min(best, std::hypot(x - to_double(v.x), y - to_double(v.y)));
      CHECK(best <= tolerance * 1.01);
    }
  };
  for (const PolygonWithHoles* p : {&b.inner, &b.outer}) {
    check_ring(p->outer);
    for (const Ring& h : p->holes) check_ring(h);
  }
}

}  // namespace

TEST_CASE("the polygons of a parabolic region lie inside and around it", "[curves]") {
  const CurvedRegion region = parsed("M -1 0 Q 0 2 1 0 Z");
  for (const Rational& tolerance : {Rational(1, 10), Rational(1, 1000)}) {
    INFO("tolerance " << to_double(tolerance));
    auto r = region_bounds(region, tolerance);
    REQUIRE(std::holds_alternative<RegionBounds>(r));
    const RegionBounds& b = std::get<RegionBounds>(r);
    CHECK(b.inner.holes.empty());
    check_containment(b, under_parabola, -2, -1, 2, 2);
    check_tolerance(b, region, to_double(tolerance));
    // The curve itself is the region's boundary: never strictly inside the inner polygon, never
    // outside the outer one.
    for (int k = 0; k <= 50; ++k) {
      const Point2 p = point_at(region.curves[0].segments[0], Rational(k, 50));
      CHECK(geom::side_of_polygon(p, b.inner) != geom::Side::Inside);
      CHECK(geom::side_of_polygon(p, b.outer) != geom::Side::Outside);
    }
  }
}

TEST_CASE("the polygons of a cubic region lie inside and around it", "[curves]") {
  const CurvedRegion region = cubic_region();
  auto r = region_bounds(region, Rational(1, 200));
  REQUIRE(std::holds_alternative<RegionBounds>(r));
  const RegionBounds& b = std::get<RegionBounds>(r);
  check_containment(b, under_cubic, -1, -1, 2, 2);
  check_tolerance(b, region, 1.0 / 200);
  CHECK(b.pieces > 3);
}

TEST_CASE("a region with a hole keeps it in both polygons", "[curves]") {
  // A square with the parabolic region as its hole: the object is the square less the open
  // region (the hole's boundary belongs to the object).
  const CurvedRegion region = parsed("M -2 -2 L 2 -2 L 2 2 L -2 2 Z M -1 0 Q 0 2 1 0 Z");
  const Membership member = [](const Point2& p) {
    const bool in_square = p.x >= -2 && p.x <= 2 && p.y >= -2 && p.y <= 2;
    const bool in_hole = p.y > 0 && p.y < 1 - p.x * p.x;
    return in_square && !in_hole;
  };
  auto r = region_bounds(region, Rational(1, 100));
  REQUIRE(std::holds_alternative<RegionBounds>(r));
  const RegionBounds& b = std::get<RegionBounds>(r);
  REQUIRE(b.inner.holes.size() == 1);
  REQUIRE(b.outer.holes.size() == 1);
  check_containment(b, member, -3, -3, 3, 3);
  check_tolerance(b, region, 1.0 / 100);
}

TEST_CASE("a point of a Bezier curve is its Bernstein sum, exactly", "[curves]") {
  const CurveSegment s{{{0, 0}, {Rational(1, 3), 5}, {2, -1}, {3, 2}}};
  // At t = 1/2 the Bernstein weights are 1/8, 3/8, 3/8, 1/8.
  CHECK(point_at(s, Rational(1, 2)) ==
        Point2{Rational(5, 4), Rational(7, 4)});  // (1 + 6 + 3) / 8, (15 - 3 + 2) / 8
  CHECK(point_at(s, 0) == s.control.front());
  CHECK(point_at(s, 1) == s.control.back());
}

TEST_CASE("curves that cross give no polygons, with the reason", "[curves]") {
  // A figure eight: the chord ring crosses itself at every subdivision.
  const CurvedRegion eight = parsed("M 0 0 L 2 2 L 2 0 L 0 2 Z");
  auto r = region_bounds(eight, Rational(1, 100));
  REQUIRE(std::holds_alternative<RegionBoundsProblem>(r));
  CHECK(std::get<RegionBoundsProblem>(r).message.find("cross") != std::string::npos);
  CHECK(std::holds_alternative<RegionBoundsProblem>(region_bounds(eight, Rational(0))));
}
