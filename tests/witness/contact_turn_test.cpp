// The validator's exact rule for turning out of a contact (lib/src/contact_turn.*, issue 18,
// item 7): hand-checked contacts, and on random ones, every turn it accepts is clear at a
// thousand sampled angles.
#include "witness/contact_turn.hpp"
#include "geometry/convex_overlap.hpp"
#include "support/fraction.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <random>

using namespace cagecheck;
using cagecheck::detail::turn_keeps_clear;

namespace {

std::vector<Ring> square_triangles() {
  return {{Point2{-1, -1}, Point2{1, -1}, Point2{1, 1}},
          {Point2{-1, -1}, Point2{1, 1}, Point2{-1, 1}}};
}

// The smallest distance from the robot's centre, turned back by t in [0, phi], to the ring, at
// `samples` angles (doubles: a check of the exact rule, not a proof).
double sampled_clearance(const Ring& ring, double cx, double cy, double phi, int samples) {
  double best = HUGE_VAL;
  for (int k = 0; k <= samples; ++k) {
    const double t = phi * k / samples;
    const double x = std::cos(t) * cx + std::sin(t) * cy, y = -std::sin(t) * cx + std::cos(t) * cy;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const double ax = to_double(ring[i].x), ay = to_double(ring[i].y);
      const double bx = to_double(ring[(i + 1) % ring.size()].x),
                   by = to_double(ring[(i + 1) % ring.size()].y);
      const double dx = bx - ax, dy = by - ay;
      const double s = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      best = std::min(best, std::hypot(x - ax - s * dx, y - ay - s * dy));
    }
  }
  return best;
}

// A triangle with corners at tenths of `coordinate`'s draws, counter-clockwise; nothing when
// the three are collinear.
std::optional<Ring> random_triangle(std::mt19937_64& random,
                                    std::uniform_int_distribution<int>& coordinate) {
  Ring t{Point2{test::fraction(coordinate(random), 10), test::fraction(coordinate(random), 10)},
         Point2{test::fraction(coordinate(random), 10), test::fraction(coordinate(random), 10)},
         Point2{test::fraction(coordinate(random), 10), test::fraction(coordinate(random), 10)}};
  const Rational area =
      (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[1].y - t[0].y) * (t[2].x - t[0].x);
  if (area == 0) return std::nullopt;
  if (area < 0) std::swap(t[1], t[2]);
  return t;
}

}  // namespace

TEST_CASE("a turn out of a corner contact is clear one way and not the other", "[contact-turn]") {
  // A robot of radius 5 at (4, 5) touches the square's corner (1, 1) (distance 5). In the body
  // frame a counter-clockwise turn moves the centre clockwise about the origin, towards the
  // corner: |q - a|^2 = 43 - 2 (9 cos t + sin t) falls below 25 for small t > 0.
  const Point2 centre{4, 5};
  const ExactRotation ccw = rotation_near(0.01, 1e-9);
  const ExactRotation cw = rotation_near(-0.01, 1e-9);
  CHECK_FALSE(turn_keeps_clear(square_triangles(), centre, Rational(5), ccw));
  CHECK(turn_keeps_clear(square_triangles(), centre, Rational(5), cw));
  CHECK(turn_keeps_clear(square_triangles(), centre, Rational(5), rotation_near(-0.3, 1e-9)));
  // Past a quarter turn the rule does not answer.
  CHECK_FALSE(turn_keeps_clear(square_triangles(), centre, Rational(5), rotation_near(-1.7, 1e-9)));
}

TEST_CASE("a turn against a face contact at the face's middle is refused both ways",
          "[contact-turn]") {
  // Robot of radius 1 at (2, 0) touching the edge x = 1 at its middle: the turned edge comes
  // nearer, 2 cos t - 1 < 1, for every t != 0.
  for (const double phi : {0.01, -0.01, 0.2, -0.2}) {
    CHECK_FALSE(
        turn_keeps_clear(square_triangles(), Point2{2, 0}, Rational(1), rotation_near(phi, 1e-9)));
  }
  // With room to spare it is clear: radius 1/2 at (2, 0), a turn of 0.2 rad (2 cos 0.2 - 1 > 0.96).
  CHECK(
      turn_keeps_clear(square_triangles(), Point2{2, 0}, Rational(1, 2), rotation_near(0.2, 1e-9)));
}

TEST_CASE("every turn the exact rule accepts is clear at sampled angles", "[contact-turn]") {
  std::mt19937_64 random(18007);
  std::uniform_int_distribution<int> coordinate(-40, 40);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // A random triangle and a robot near it.
    const std::optional<Ring> drawn = random_triangle(random, coordinate);
    if (!drawn) continue;
    const Ring& t = *drawn;
    const Point2 centre{test::fraction(coordinate(random), 8),
                        test::fraction(coordinate(random), 8)};
    // Radius: the distance rounded down to a thousandth (a contact where that is exact).
    Rational d2 = detail::squared_distance_to_triangle(centre, t);
    if (d2 == 0) continue;
    const Rational radius =
        Rational(static_cast<long>(std::floor(std::sqrt(to_double(d2)) * 1000)), 1000);
    if (radius <= 0) continue;
    const double phi = angle(random);
    const ExactRotation turn = rotation_near(phi, 1e-9);
    if (turn_keeps_clear({t}, centre, radius, turn)) {
      ++accepted;
      INFO("trial " << trial << " phi " << phi);
      CHECK(sampled_clearance(t, to_double(centre.x), to_double(centre.y), phi, 2000) >=
            to_double(radius) - 1e-9);
    } else {
      ++refused;
    }
  }
  // Both answers occur, so the check above is not vacuous.
  CHECK(accepted > 20);
  CHECK(refused > 20);
}

TEST_CASE("every turn out of an exact contact the rule accepts is clear at sampled angles",
          "[contact-turn]") {
  std::mt19937_64 random(18107);
  std::uniform_int_distribution<int> coordinate(-30, 30);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  // Rational unit vectors from Pythagorean triples, all four quadrants.
  const std::vector<std::pair<int, int>> triples = {{3, 4},  {5, 12},  {8, 15},
                                                    {7, 24}, {20, 21}, {12, 35}};
  const int signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  int contacts = 0, accepted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::optional<Ring> drawn = random_triangle(random, coordinate);
    if (!drawn) continue;
    const Ring& t = *drawn;
    const auto [p, q] = triples[static_cast<std::size_t>(trial) % triples.size()];
    const int* s = signs[(trial / 7) % 4];
    const Rational hyp = Rational(p * p + q * q);
    const Rational h = Rational(static_cast<long>(std::lround(std::sqrt(to_double(hyp)))));
    const Rational radius(1 + trial % 5, 4);
    const Point2& v = t[static_cast<std::size_t>(trial) % 3];
    const Point2 centre{v.x + radius * s[0] * p / h, v.y + radius * s[1] * q / h};
    // A contact only when the vertex is the nearest point (the direction in its normal cone).
    if (detail::squared_distance_to_triangle(centre, t) != radius * radius) continue;
    ++contacts;
    const double phi = angle(random);
    if (turn_keeps_clear({t}, centre, radius, rotation_near(phi, 1e-9))) {
      ++accepted;
      INFO("trial " << trial << " phi " << phi);
      CHECK(sampled_clearance(t, to_double(centre.x), to_double(centre.y), phi, 2000) >=
            to_double(radius) - 1e-9);
    }
  }
  CHECK(contacts > 300);
  CHECK(accepted > 50);
}

TEST_CASE("the rule's filters change none of its answers", "[contact-turn][filter]") {
  // Bodies of a dozen random triangles, robots near them (a contact rounded to a thousandth) or
  // far from them, random turns: the rule with its box cull and interval enclosures answers as
  // the rationals alone do.
  std::mt19937_64 random(40401);
  std::uniform_int_distribution<int> coordinate(-40, 40);
  std::uniform_int_distribution<int> far_coordinate(-160, 160);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  int accepted = 0, refused = 0, beyond_reach = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Ring> body;
    while (body.size() < 12) {
      if (auto t = random_triangle(random, coordinate)) body.push_back(*t);
    }
    const Point2 centre{test::fraction(far_coordinate(random), 8),
                        test::fraction(far_coordinate(random), 8)};
    Rational d2 = detail::squared_distance_to_triangle(centre, body[0]);
    for (const Ring& t : body) d2 = std::min(d2, detail::squared_distance_to_triangle(centre, t));
    if (d2 == 0) continue;
    const double d = std::sqrt(to_double(d2));
    // Half the time a near contact, half the time a robot of half the distance.
    const double r = trial % 2 == 0 ? std::floor(d * 1000) / 1000 : d / 2;
    const Rational radius(static_cast<long>(std::floor(r * 1000)), 1000);
    if (radius <= 0) continue;
    const double phi = angle(random);
    const ExactRotation turn = rotation_near(phi, 1e-9);
    // The centre turns through a chord of 2 |c| sin(|phi| / 2): beyond that plus the radius, the
    // nearest triangle is culled.
    const double chord =
        2 * std::hypot(to_double(centre.x), to_double(centre.y)) * std::sin(std::abs(phi) / 2);
    if (d > to_double(radius) + chord + 1e-6) ++beyond_reach;
    const bool filtered = turn_keeps_clear(body, centre, radius, turn);
    INFO("trial " << trial << " phi " << phi);
    CHECK(filtered == turn_keeps_clear(body, centre, radius, turn, false));
    ++(filtered ? accepted : refused);
  }
  CHECK(accepted > 30);
  CHECK(refused > 30);
  CHECK(beyond_reach > 10);
}
