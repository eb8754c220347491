// The validator's boxes of placed triangles, made in intervals of doubles from the body frame
// (witness/placed_boxes.hpp): each holds the triangle placed exactly, at every scale.
#include "witness/placed_boxes.hpp"
#include "support/fraction.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace cagecheck;

TEST_CASE("placed boxes hold the exactly placed triangles", "[witness][interval]") {
  std::mt19937_64 random(40402);
  std::uniform_int_distribution<int> coordinate(-1000, 1000);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int checked = 0;
  for (const double scale : {1e-9, 1.0, 1e7}) {
    for (int trial = 0; trial < 60; ++trial) {
      const Rational s(scale);
      std::vector<Ring> body(5);
      std::vector<std::vector<detail::EnclosedPoint>> enclosures(5);
      for (std::size_t k = 0; k < body.size(); ++k) {
        for (int corner = 0; corner < 3; ++corner) {
          const Point2 v{s * test::fraction(coordinate(random), 7),
                         s * test::fraction(coordinate(random), 7)};
          body[k].push_back(v);
          enclosures[k].push_back(detail::EnclosedPoint::of(v));
        }
      }
      const ExactRotation r = rotation_near(angle(random), 1e-9);
      const Point2 at{s * test::fraction(coordinate(random), 3),
                      s * test::fraction(coordinate(random), 3)};
      const std::vector<detail::CertifiedBox> boxes = detail::placed_boxes(enclosures, r, at);
      REQUIRE(boxes.size() == body.size());
      for (std::size_t k = 0; k < body.size(); ++k) {
        double xmin = HUGE_VAL, xmax = -HUGE_VAL;
        for (const Point2& v : body[k]) {
          const Point2 q = r.apply(v);
          const Rational x = at.x + q.x, y = at.y + q.y;
          CHECK(Rational(boxes[k].xlo) <= x);
          CHECK(x <= Rational(boxes[k].xhi));
          CHECK(Rational(boxes[k].ylo) <= y);
          CHECK(y <= Rational(boxes[k].yhi));
          xmin = std::min(xmin, to_double(x));
          xmax = std::max(xmax, to_double(x));
          ++checked;
        }
        // Tight as well as sound: wider than the exact extent by rounding only (the coordinates
        // are at most about 500 times the scale).
        CHECK(boxes[k].xhi - boxes[k].xlo <= (xmax - xmin) + 1e-9 * scale);
      }
    }
  }
  CHECK(checked == 3 * 60 * 5 * 3);
}
