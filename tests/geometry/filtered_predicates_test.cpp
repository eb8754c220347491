// White-box tests of the floating-point filters in front of exact predicates: the filtered
// answer must be the exact one, including where plain doubles get it wrong.
#include "geometry/certified_box.hpp"
#include "geometry/quick_double.hpp"
#include "geometry/ring_geometry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace cagecheck;

namespace {

int exact_orientation(const Point2& a, const Point2& b, const Point2& c) {
  const Rational d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

Point2 point(double x, double y) {
  return Point2{Rational(x), Rational(y)};
}

// A rational with an odd denominator of up to `digits` digits near `value`: its double is never
// exact, unlike the dyadic rationals that doubles convert to.
Rational odd_near(double value, std::mt19937_64& random, int digits) {
  mpz_class den;
  mpz_ui_pow_ui(den.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  den += static_cast<unsigned long>(random() % 1000) * 2 + 1;  // 10^digits + odd: odd
  Rational q(mpz_class(Rational(value) * Rational(den)), den);
  q.canonicalize();
  return q;
}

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
      const double cx = to_double(a.x) + t * to_double(b.x - a.x),
                   cy = to_double(a.y) + t * to_double(b.y - a.y);
      for (const Point2& c :
           {point(cx, cy), point(std::nextafter(cx, 1e300), cy),
            Point2{a.x + Rational(t) * (b.x - a.x), a.y + Rational(t) * (b.y - a.y)},
            Point2{a.x + Rational(t) * (b.x - a.x) + tiny(), a.y + Rational(t) * (b.y - a.y)},
            point(scale * unit(random), scale * unit(random))}) {
        const int exact = exact_orientation(a, b, c);
        if (exact == 0 || std::abs(to_double((b.x - a.x) * (c.y - a.y) -
                                             (b.y - a.y) * (c.x - a.x))) < 1e-10 * scale * scale) {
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
      const double naive = (to_double(b.x) - px) * (to_double(c.y) - py) -
                           (to_double(b.y) - py) * (to_double(c.x) - px);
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

TEST_CASE("quick_double errs by less than 3 * 2^-52 relative", "[geometry][filter]") {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const double scale : {1e-300, 1e-150, 1e-3, 1.0, 1e20, 1e150, 1e300}) {
    for (const int digits : {1, 15, 40, 400}) {
      for (int k = 0; k < 50; ++k) {
        const Rational q = odd_near(scale * unit(random), random, digits);
        const double d = detail::quick_double(q);
        REQUIRE(std::isfinite(d));
        const Rational error = abs(Rational(d) - q);
        INFO("scale " << scale << ", " << digits << " digits");
        REQUIRE(error <= Rational(3) * Rational(std::ldexp(1.0, -52)) * abs(q) +
                             Rational(std::ldexp(1.0, -1074)));
      }
    }
  }
}

TEST_CASE("filtered orientation is exact on odd denominators and repeated points",
          "[geometry][filter]") {
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const double scale : {1e-100, 1e-3, 1.0, 1e8, 1e100}) {
    for (int k = 0; k < 200; ++k) {
      const Point2 a{odd_near(scale * unit(random), random, 20),
                     odd_near(scale * unit(random), random, 20)};
      const Point2 b{odd_near(scale * unit(random), random, 25),
                     odd_near(scale * unit(random), random, 25)};
      const Rational t = odd_near(unit(random), random, 12);
      const Point2 on{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};  // exactly on the line
      // One part in 10^30 off the line: far below what the converted doubles can resolve.
      const Point2 off{
          on.x + abs(b.y - a.y) / Rational(mpz_class("1000000000000000000000000000000")), on.y};
      for (const Point2& c : {on, off, a, b}) {
        INFO("scale " << scale);
        REQUIRE(geom::orientation(a, b, c) == exact_orientation(a, b, c));
        REQUIRE(geom::orientation(c, a, b) == exact_orientation(c, a, b));
      }
      REQUIRE(geom::orientation(a, a, b) == 0);
    }
  }
}

TEST_CASE("beyond_line culls only triangles farther than the clearance from the segment",
          "[geometry][filter]") {
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> unit(-1, 1);
  int culled = 0, kept = 0;
  for (const double scale : {1e-6, 1.0, 1e6}) {
    for (int k = 0; k < 400; ++k) {
      const Point2 p{odd_near(scale * unit(random), random, 18),
                     odd_near(scale * unit(random), random, 18)};
      const Point2 q{odd_near(scale * unit(random), random, 18),
                     odd_near(scale * unit(random), random, 18)};
      Ring triangle;
      for (int i = 0; i < 3; ++i) {
        triangle.push_back(Point2{odd_near(scale * unit(random), random, 18),
                                  odd_near(scale * unit(random), random, 18)});
      }
      // The clearance is the exact distance from the line to the nearest corner, or a hair
      // below or above it: the cull must keep every triangle whose corner is within it.
      const Rational dx = q.x - p.x, dy = q.y - p.y;
      Rational nearest = -1;
      bool same_side = true;
      int side = 0;
      for (const Point2& w : triangle) {
        const Rational det = dx * (w.y - p.y) - dy * (w.x - p.x);
        const Rational d2 = det * det / (dx * dx + dy * dy);
        if (nearest < 0 || d2 < nearest) nearest = d2;
        const int s = sgn(det);
        if (side == 0) side = s;
        same_side = same_side && s == side && s != 0;
      }
      const double distance = std::sqrt(to_double(nearest));
      for (const double clearance : {distance * (1 - 1e-6), std::nextafter(distance, 0.0), distance,
                                     distance * (1 + 1e-15), distance * 0.5}) {
        const bool cull = detail::beyond_line(p, q, triangle, clearance);
        if (cull) {
          ++culled;
          REQUIRE(same_side);
          REQUIRE(Rational(clearance) * Rational(clearance) < nearest);
        } else {
          ++kept;
        }
      }
    }
  }
  CHECK(culled > 500);  // the cull does cull where the margin is clear
  CHECK(kept > 500);    // and keeps the near-critical clearances
}

namespace {

// The exact squared distance between two disjoint convex rings: the least over pairs of a corner
// of one and an edge of the other (0 when a corner of one lies inside the other or edges cross,
// which the caller excludes by asking only for pairs apart along some line).
Rational ring_distance_squared(const Ring& a, const Ring& b) {
  Rational best = -1;
  for (int pass = 0; pass < 2; ++pass) {
    const Ring& own = pass == 0 ? a : b;
    const Ring& other = pass == 0 ? b : a;
    for (const Point2& w : other) {
      for (std::size_t i = 0; i < own.size(); ++i) {
        const Rational d = geom::squared_distance_to_segment(w, own[i], own[(i + 1) % own.size()]);
        if (best < 0 || d < best) best = d;
      }
    }
  }
  return best;
}

Ring counter_clockwise(Ring t) {
  const Rational det =
      (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[1].y - t[0].y) * (t[2].x - t[0].x);
  if (det < 0) std::swap(t[1], t[2]);
  return t;
}

}  // namespace

TEST_CASE("convex_apart culls only triangles farther apart than the clearance",
          "[geometry][filter]") {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(-1, 1);
  int culled = 0, kept = 0;
  for (const double scale : {1e-6, 1.0, 1e6}) {
    for (int k = 0; k < 300; ++k) {
      Ring a, b;
      const double shift = scale * 2.5 * unit(random);
      for (int i = 0; i < 3; ++i) {
        a.push_back(Point2{odd_near(scale * unit(random), random, 18),
                           odd_near(scale * unit(random), random, 18)});
        b.push_back(Point2{odd_near(shift + scale * unit(random), random, 18),
                           odd_near(scale * unit(random), random, 18)});
      }
      a = counter_clockwise(a);
      b = counter_clockwise(b);
      // Clearances about the true distance where the pair is apart, and small ones otherwise:
      // a cull must prove the pair farther apart than the clearance.
      const bool disjoint = detail::convex_apart(a, b, 0);
      const double distance = disjoint ? std::sqrt(to_double(ring_distance_squared(a, b))) : 0;
      for (const double clearance : {distance * (1 - 1e-6), std::nextafter(distance, 0.0), distance,
                                     distance * (1 + 1e-15), distance * 0.5, 0.0, scale * 1e-3}) {
        if (!detail::convex_apart(a, b, clearance)) {
          ++kept;
          continue;
        }
        ++culled;
        REQUIRE(disjoint);
        REQUIRE(Rational(clearance) * Rational(clearance) < ring_distance_squared(a, b));
      }
    }
  }
  CHECK(culled > 300);  // the cull does cull where the gap is clear
  CHECK(kept > 300);    // and keeps the pairs at or within the clearance
}

TEST_CASE("orientation is exact where points share a coordinate", "[geometry][filter]") {
  // The fallback decides by the signs of the coordinate differences when a product vanishes or
  // the two products differ in sign (axis-aligned walls, slots, plates); every mix of shared,
  // nearly shared (one part in 10^30) and free coordinates is compared with the exact sign.
  std::mt19937_64 random(20261222);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Rational nudge = Rational(1) / Rational(mpz_class("1000000000000000000000000000000"));
  int decided_by_signs = 0;
  for (int k = 0; k < 400; ++k) {
    const Rational xs[3] = {odd_near(unit(random), random, 15), odd_near(unit(random), random, 15),
                            odd_near(unit(random), random, 15)};
    const Rational ys[3] = {odd_near(unit(random), random, 15), odd_near(unit(random), random, 15),
                            odd_near(unit(random), random, 15)};
    for (int mask = 0; mask < 81; ++mask) {
      // Each of b.x, b.y, c.x, c.y is a's (0), a's nudged by 10^-30 (1) or its own (2).
      int m = mask;
      Rational coord[4];
      for (int i = 0; i < 4; ++i, m /= 3) {
        const Rational& own = i % 2 == 0 ? xs[1 + i / 2] : ys[1 + i / 2];
        const Rational& base = i % 2 == 0 ? xs[0] : ys[0];
        coord[i] = m % 3 == 0 ? base : m % 3 == 1 ? Rational(base + nudge) : own;
      }
      const Point2 a{xs[0], ys[0]};
      const Point2 b{coord[0], coord[1]};
      const Point2 c{coord[2], coord[3]};
      const int exact = exact_orientation(a, b, c);
      const bool shares = b.x == a.x || b.y == a.y || c.x == a.x || c.y == a.y;
      decided_by_signs += shares ? 1 : 0;
      REQUIRE(geom::orientation(a, b, c) == exact);
      REQUIRE(geom::orientation(b, c, a) == exact);
      REQUIRE(geom::orientation(a, c, b) == -exact);
    }
  }
  CHECK(decided_by_signs > 20000);
}

TEST_CASE("side_of_ring skips only edges that cannot matter", "[geometry][filter]") {
  // Against the plain crossing-number test on every edge: points on vertices, on edges, on the
  // height of a vertex, inside and outside, of an axis-aligned comb and of a random star.
  auto plain = [](const Point2& p, const Ring& ring) {
    bool inside = false;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2& a = ring[i];
      const Point2& b = ring[(i + 1) % ring.size()];
      if (exact_orientation(a, b, p) == 0 && std::min(a.x, b.x) <= p.x &&
          p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y))
        return geom::Side::OnBoundary;
      if ((a.y > p.y) != (b.y > p.y)) {
        const int o = exact_orientation(a, b, p);
        if ((b.y > a.y && o > 0) || (b.y <= a.y && o < 0)) inside = !inside;
      }
    }
    return inside ? geom::Side::Inside : geom::Side::Outside;
  };
  const Ring comb{point(0, 0), point(4, 0), point(4, 3), point(3, 3), point(3, 1),
                  point(2, 1), point(2, 3), point(1, 3), point(1, 1), point(0, 1)};
  std::mt19937_64 random(20261223);
  std::uniform_real_distribution<double> unit(-1, 1);
  Ring star;
  for (int i = 0; i < 12; ++i) {
    const double r = i % 2 == 0 ? 1.0 : 0.4 + 0.2 * unit(random);
    star.push_back(point(r * std::cos(i * M_PI / 6), r * std::sin(i * M_PI / 6)));
  }
  int boundary = 0;
  for (const Ring* ring : {&comb, static_cast<const Ring*>(&star)}) {
    std::vector<Point2> probes;
    for (std::size_t i = 0; i < ring->size(); ++i) {
      const Point2& a = (*ring)[i];
      const Point2& b = (*ring)[(i + 1) % ring->size()];
      probes.push_back(a);
      probes.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
      probes.push_back({a.x - 1, a.y});
      probes.push_back({a.x + Rational(1, 7), a.y});
      probes.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2 + Rational(1, 1000)});
    }
    for (int k = 0; k < 200; ++k) probes.push_back(point(4 * unit(random), 4 * unit(random)));
    for (const Point2& p : probes) {
      const geom::Side expected = plain(p, *ring);
      boundary += expected == geom::Side::OnBoundary ? 1 : 0;
      REQUIRE(geom::side_of_ring(p, *ring) == expected);
    }
  }
  CHECK(boundary >= 44);  // every vertex and edge midpoint of both rings
}
