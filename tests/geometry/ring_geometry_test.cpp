#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include "geometry/ring_geometry.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cagecheck;

TEST_CASE("rotations are exact and their angles are bounded rigorously", "[rotation]") {
  for (double degrees : {0.0, 1e-3, 1.0, 30.0, 45.0, 89.999, 90.0, 135.0, 179.9, 180.0, -30.0,
                         -179.5, 270.0, 359.0}) {
    for (double tolerance : {1e-3, 1e-6, 1e-9, 1e-12}) {
      const double radians = degrees * M_PI / 180.0;
      INFO(degrees << " deg, tolerance " << tolerance);
      const ExactRotation r = rotation_near(radians, tolerance);
      CHECK(r.cos * r.cos + r.sin * r.sin == 1);
      CHECK(r.angle_lower <= r.angle_upper);
      CHECK(angle_error_bound(r, radians) <= tolerance);
      // The double estimate of the angle agrees with the bounds.
      const double estimate = std::atan2(to_double(r.sin), to_double(r.cos));
      const double wrapped = std::remainder(estimate - r.angle_estimate(), 2 * M_PI);
      CHECK(std::abs(wrapped) < 1e-9);
    }
  }
}

TEST_CASE("quarter turns are exact", "[rotation]") {
  const ExactRotation r = rotation_near(M_PI / 2, 1e-9);
  CHECK(r.cos == 0);
  CHECK(r.sin == 1);
  const ExactRotation h = rotation_near(-M_PI, 1e-9);
  CHECK(h.cos == -1);
  CHECK(h.sin == 0);
}

TEST_CASE("looser tolerances give smaller denominators", "[rotation]") {
  const ExactRotation coarse = rotation_near(0.3, 1e-2);
  const ExactRotation fine = rotation_near(0.3, 1e-10);
  CHECK(coarse.cos.get_den() < fine.cos.get_den());
}

TEST_CASE("inscribed disc polygons have their corners on the circle", "[disc]") {
  const Rational r(3, 7);
  for (int m : {4, 7, 32, 100}) {
    const Ring p = disc_polygon(r, m, DiscBound::Inscribed);
    REQUIRE(p.size() == static_cast<std::size_t>(m));
    for (const Point2& v : p) CHECK(v.x * v.x + v.y * v.y == r * r);
  }
}

TEST_CASE("circumscribed disc polygons have every edge tangent to the circle", "[disc]") {
  const Rational r(5, 2);
  for (int m : {4, 9, 32, 64}) {
    const Ring p = disc_polygon(r, m, DiscBound::Circumscribed);
    REQUIRE(p.size() == static_cast<std::size_t>(m));
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point2& a = p[i];
      const Point2& b = p[(i + 1) % p.size()];
      // Squared distance from the origin to the edge's line is r^2: (a x b)^2 = r^2 |b - a|^2.
      const Rational cross = a.x * b.y - a.y * b.x;
      const Rational dx = b.x - a.x;
      const Rational dy = b.y - a.y;
      CHECK(cross * cross == r * r * (dx * dx + dy * dy));
      CHECK(cross > 0);  // counter-clockwise, origin on the left: the disc is inside
    }
  }
}

TEST_CASE("disc polygons are convex and counter-clockwise", "[disc]") {
  for (DiscBound bound : {DiscBound::Inscribed, DiscBound::Circumscribed}) {
    const Ring p = disc_polygon(Rational(1), 16, bound);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point2& a = p[i];
      const Point2& b = p[(i + 1) % p.size()];
      const Point2& c = p[(i + 2) % p.size()];
      CHECK((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0);
    }
  }
}

namespace {

// Largest x . u over the ring's corners, u = (cos a, sin a), in doubles (far finer than the
// 1e-3 gaps the checks below look for).
double support(const Ring& p, double a) {
  double best = -1e300;
  for (const Point2& v : p)
    best = std::max(best, to_double(v.x) * std::cos(a) + to_double(v.y) * std::sin(a));
  return best;
}

}  // namespace

TEST_CASE("disc polygons reach the circle in the directions they face", "[disc]") {
  const Rational r(5, 2);
  // Between two corners of the 8-gon (pi / 8 from each) and two near each other.
  const std::vector<double> facing{M_PI / 8, 2.0, 2.0 + 1e-4, -1.0};
  for (DiscBound bound : {DiscBound::Inscribed, DiscBound::Circumscribed}) {
    const Ring plain = disc_polygon(r, 8, bound);
    const Ring faced = disc_polygon(r, 8, bound, facing);
    REQUIRE(faced.size() == plain.size() + facing.size());
    for (std::size_t i = 0; i < faced.size(); ++i) {
      const Point2& a = faced[i];
      const Point2& b = faced[(i + 1) % faced.size()];
      const Point2& c = faced[(i + 2) % faced.size()];
      CHECK((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0);  // convex, CCW
      if (bound == DiscBound::Inscribed) {
        CHECK(a.x * a.x + a.y * a.y == r * r);
      } else {
        const Rational cross = a.x * b.y - a.y * b.x;
        const Rational dx = b.x - a.x, dy = b.y - a.y;
        CHECK(cross * cross == r * r * (dx * dx + dy * dy));
      }
    }
    // In each facing direction the polygon reaches the circle (its corner or tangent point is
    // within 1e-8 rad of it), where the plain 8-gon falls short (inscribed: r cos(pi / 8)) or
    // stands out (circumscribed).
    for (double a : facing) {
      INFO("direction " << a);
      CHECK(std::abs(support(faced, a) - 2.5) < 1e-7);
      CHECK(std::abs(support(plain, a) - 2.5) > 1e-3);
    }
  }
}

TEST_CASE("a facing direction next to a corner adds nothing", "[disc]") {
  // 0 is a corner of every spread polygon; 2 pi - 1e-9 is the same direction across the wrap.
  for (double a : {0.0, 1e-9, 2 * M_PI - 1e-9, M_PI / 2}) {
    INFO("direction " << a);
    CHECK(disc_polygon(Rational(1), 16, DiscBound::Inscribed, {a}).size() == 16);
  }
  CHECK(disc_polygon(Rational(1), 16, DiscBound::Inscribed, {0.3, 0.3}).size() == 17);
}

TEST_CASE("disc polygons from kept directions are the same polygons, at every radius", "[disc]") {
  // The slice builder keeps one DiscDirections per corner count and draws every radius and
  // facing set from it: each must be exactly the polygon made from scratch.
  const DiscDirections kept(32);
  CHECK(kept.vertices == 32);
  CHECK(kept.spread.size() == 32);
  const std::vector<double> facing{0.1, 1.0, 2.5, -2.0};
  for (const Rational& r : {Rational(1, 3), Rational(2), Rational(149, 7)}) {
    for (DiscBound bound : {DiscBound::Inscribed, DiscBound::Circumscribed}) {
      const Ring plain = disc_polygon(r, kept, bound);
      const Ring faced = disc_polygon(r, kept, bound, facing);
      const Ring fresh_plain = disc_polygon(r, 32, bound);
      const Ring fresh_faced = disc_polygon(r, 32, bound, facing);
      REQUIRE(plain.size() == fresh_plain.size());
      REQUIRE(faced.size() == fresh_faced.size());
      CHECK(faced.size() == 36);
      for (std::size_t i = 0; i < plain.size(); ++i) CHECK(plain[i] == fresh_plain[i]);
      for (std::size_t i = 0; i < faced.size(); ++i) CHECK(faced[i] == fresh_faced[i]);
    }
  }
  CHECK_THROWS_AS(DiscDirections(3), std::invalid_argument);
  CHECK_THROWS_AS(disc_polygon(Rational(0), kept, DiscBound::Inscribed), std::invalid_argument);
}

TEST_CASE("a segment's squared distance to a polygon's boundary, holes included", "[geometry]") {
  // A 4x4 square with a 2x2 hole, both centred at the origin.
  const Rational one(1), two(2);
  const PolygonWithHoles p{Ring{{-two, -two}, {two, -two}, {two, two}, {-two, two}},
                           {Ring{{-one, -one}, {one, -one}, {one, one}, {-one, one}}}};
  const Point2 o{Rational(0), Rational(0)};
  CHECK(geom::squared_distance_to_boundary(o, o, p) == 1);  // a point: to the hole's sides
  const Point2 q{Rational(1, 2), Rational(0)};
  CHECK(geom::squared_distance_to_boundary(o, q, p) == Rational(1, 4));  // its far end
  CHECK(geom::squared_distance_to_boundary(o, Point2{Rational(3), Rational(0)}, p) == 0);
  // Outside, beside a corner: the corner's distance to the segment, not an end's.
  const Point2 a{Rational(3), Rational(-3)}, b{Rational(3), Rational(3)};
  CHECK(geom::squared_distance_to_boundary(a, b, p) == 1);
}

TEST_CASE("a clipped ring keeps only its strictly left-turning corners", "[geometry]") {
  // A square with a corner in the middle of its bottom side and a spike folded back from its
  // left side: the square's four corners remain, in order; a corner given twice turns nowhere
  // (both copies go).
  const Ring ring{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 1}, {-1, 1}, {0, 1}};
  const Ring corners = geom::left_turning_corners(ring);
  REQUIRE(corners.size() == 4);
  CHECK(corners[0] == Point2{0, 0});
  CHECK(corners[1] == Point2{2, 0});
  CHECK(corners[2] == Point2{2, 2});
  CHECK(corners[3] == Point2{0, 2});
  CHECK(geom::left_turning_corners({{0, 0}, {2, 0}, {2, 2}, {2, 2}, {0, 2}}).size() == 3);
}
