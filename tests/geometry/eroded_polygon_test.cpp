// Obstacles eroded by a position error (geometry/eroded_polygon): every corner of every piece
// lies inside the polygon at distance at least delta from each of its edges (checked exactly,
// squared distances to segments), and the pieces keep most of the exact erosion's area.
#include "geometry/eroded_polygon.hpp"
#include "geometry/ring_geometry.hpp"
#include "support/exact_rings.hpp"

#include <catch2/catch.hpp>

using namespace cagecheck;
using cagecheck::test::ring;
using detail::eroded_convex;
using detail::eroded_pieces;

namespace {

Rational squared_distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const Rational dx = b.x - a.x, dy = b.y - a.y;
  Rational t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
  t = std::clamp(t, Rational(0), Rational(1));
  const Rational ex = p.x - a.x - t * dx, ey = p.y - a.y - t * dy;
  return ex * ex + ey * ey;
}

// Winding test by crossings, exact; points on the boundary do not occur here (checked apart).
bool inside(const Point2& p, const Ring& polygon) {
  bool in = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

void check_inside_erosion(const std::vector<Ring>& pieces, const Ring& polygon,
                          const Rational& delta) {
  for (const Ring& piece : pieces) {
    for (const Point2& p : piece) {
      CHECK(inside(p, polygon));
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        CHECK(squared_distance_to_segment(p, polygon[i], polygon[(i + 1) % polygon.size()]) >=
              delta * delta);
      }
    }
  }
}

Rational area(const Ring& r) {
  return geom::twice_signed_area(r) / 2;
}

}  // namespace

TEST_CASE("a square eroded by a quarter is the inner square", "[eroded]") {
  const Ring square = ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const auto e = eroded_convex(square, Rational(1, 4));
  REQUIRE(e);
  CHECK(area(*e) == Rational(9, 4));  // axis-aligned normals have exact lengths
  check_inside_erosion({*e}, square, Rational(1, 4));
  CHECK_FALSE(eroded_convex(square, Rational(1)));  // nothing left with area
  CHECK(eroded_convex(square, Rational(0)) == square);
}

TEST_CASE("a slanted triangle eroded keeps inside the erosion and loses it past its inradius",
          "[eroded]") {
  const Ring t = ring({{0, 0}, {7, 1}, {2, 5}});
  const auto e = eroded_convex(t, Rational(1, 3));
  REQUIRE(e);
  check_inside_erosion({*e}, t, Rational(1, 3));
  // Area 33/2 over a semi-perimeter near 9.43: an inradius near 1.75.
  CHECK(eroded_convex(t, Rational(17, 10)));
  CHECK_FALSE(eroded_convex(t, Rational(18, 10)));
}

TEST_CASE("an L-shaped wall eroded piece by piece stays inside its erosion", "[eroded]") {
  const Ring l = ring({{0, 0}, {6, 0}, {6, 1}, {1, 1}, {1, 6}, {0, 6}});
  const Rational delta(1, 5);
  const std::vector<Ring> pieces = eroded_pieces(l, delta);
  REQUIRE(!pieces.empty());
  check_inside_erosion(pieces, l, delta);
  // The exact erosion has area 5.6 * 0.6 + 5 * 0.6 = 6.36; cuts between pieces lose some.
  Rational total = 0;
  for (const Ring& p : pieces) total += area(p);
  CHECK(total <= Rational(636, 100));
  CHECK(total >= Rational(5));
}
