// White-box tests of the floating-point filters in front of exact predicates: the filtered
// answer must be the exact one, including where plain doubles get it wrong.
#include "../lib/src/certified_box.hpp"
#include "../lib/src/ring_geometry.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace cagecheck;

namespace {

int exact_orientation(const Point2& a, const Point2& b, const Point2& c) {
  const Rational d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

Point2 point(double x, double y) { return Point2{Rational(x), Rational(y)}; }

Rational tiny() {  // 10^-400, below any double
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 400);
  return Rational(1) / Rational(big);
}

}  // namespace

TEST_CASE("filtered orientation equals the exact sign", "[geometry][filter]") {
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> unit(-1, 1);
  int near_collinear = 0;
  for (const double scale : {1e-150, 1e-20, 1e-3, 1.0, 7.0, 1e6, 1e30, 1e139, 1e150}) {
    for (int k = 0; k < 300; ++k) {
      const Point2 a = point(scale * unit(random), scale * unit(random));
      const Point2 b = point(scale * unit(random), scale * unit(random));
      // c on the line ab (as far as doubles can put it there), or nudged off it by a few ulps,
      // or by an exact rational amount far below any double's resolution.
      const double t = unit(random);
      const double cx = to_double(a.x) + t * to_double(b.x - a.x), cy = to_double(a.y) + t * to_double(b.y - a.y);
      for (const Point2& c : {point(cx, cy), point(std::nextafter(cx, 1e300), cy),
                              Point2{a.x + Rational(t) * (b.x - a.x), a.y + Rational(t) * (b.y - a.y)},
                              Point2{a.x + Rational(t) * (b.x - a.x) + tiny(),
                                     a.y + Rational(t) * (b.y - a.y)},
                              point(scale * unit(random), scale * unit(random))}) {
        const int exact = exact_orientation(a, b, c);
        if (exact == 0 || std::abs(to_double((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x))) <
                              1e-10 * scale * scale) {
          ++near_collinear;
        }
        INFO("scale " << scale);
        REQUIRE(geom::orientation(a, b, c) == exact);
      }
    }
  }
  // Most inputs above are the hard kind: on the line or within rounding of it.
  CHECK(near_collinear > 5000);
}

TEST_CASE("the classic failure of double orientation is decided exactly", "[geometry][filter]") {
  // Points near (0.5, 0.5) a few ulps apart: the double determinant's sign is noise there.
  const double u = std::ldexp(1.0, -53);
  const Point2 b = point(12, 12), c = point(24, 24);
  int disagreements_with_doubles = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const double px = 0.5 + i * u, py = 0.5 + j * u;
      const Point2 a = point(px, py);
      const double naive = (to_double(b.x) - px) * (to_double(c.y) - py) - (to_double(b.y) - py) * (to_double(c.x) - px);
      const int naive_sign = naive > 0 ? 1 : (naive < 0 ? -1 : 0);
      const int exact = exact_orientation(a, b, c);
      CHECK(geom::orientation(a, b, c) == exact);
      if (naive_sign != exact) ++disagreements_with_doubles;
    }
  }
  CHECK(disagreements_with_doubles > 0);  // the test exercises the exact fallback
}

TEST_CASE("certified boxes are apart only when the exact sets are", "[geometry][filter]") {
  const Point2 a = point(0, 0), b = point(1, 0);
  const Rational third = Rational(1, 3);
  // A point 1/3 above the segment: apart for clearances below 1/3, never at or above it.
  const Point2 p{Rational(1, 2), third};
  CHECK(detail::apart(detail::box_of(a, b), detail::box_of(p, p), 0.3));
  CHECK_FALSE(detail::apart(detail::box_of(a, b), detail::box_of(p, p), detail::upper(third)));
  CHECK_FALSE(detail::apart(detail::box_of(a, b), detail::box_of(p, p), 0.34));
}
