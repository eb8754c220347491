// Properties of the robustness margin (docs/testing.md) on rings of robots around a square,
// drawn so that most are cages: every breaking perturbation escapes along a witness the
// independent validator accepts and moves no robot by more than the upper bound; robots moved at
// random by less than the lower bound never let verify find an escape; the lower bound stays
// proven when a robot grows or another is added (monotonicity).
#include "support/property_support.hpp"

#include <cagecheck/quality/robustness_margin.hpp>

#include <cmath>

using namespace cagecheck;
using namespace cagecheck::testing;

namespace {

Rational grid(double v) {
  return Rational(std::round(v * 64)) / 64;
}

// n robots (4 to 6) about a square of side 2, at distance near 5/2, of radius that leaves the
// widest gap a little narrower than the square's width.
Scene ring_cage() {
  const int n = *rc::gen::inRange(4, 7);
  const double distance = 2.3 + 0.1 * *rc::gen::inRange(0, 5);
  const double radius = distance * std::sin(M_PI / n) - 1 + 0.05 * *rc::gen::inRange(1, 6);
  Scene s;
  s.object.outer = {{Rational(-1), Rational(-1)},
                    {Rational(1), Rational(-1)},
                    {Rational(1), Rational(1)},
                    {Rational(-1), Rational(1)}};
  s.reference = Point2{Rational(0), Rational(0)};
  const double turn = 0.1 * *rc::gen::inRange(0, 10);
  for (int k = 0; k < n; ++k) {
    const double phi = turn + 2 * M_PI * k / n;
    s.robots.push_back(
        Robot{{grid(distance * std::cos(phi)), grid(distance * std::sin(phi))}, grid(radius)});
  }
  s.name = "ring of " + std::to_string(n);
  return s;
}

MarginOptions quick() {
  MarginOptions o;
  o.tolerance = 0.5;  // a wide bracket: near the critical margin each verify is slow
  o.verify.max_arcs = 512;
  o.verify.time_limit = 5;
  return o;
}

// Each robot moved by a random vector shorter than `bound`: |(a, b)| <= |a| + |b|.
Scene moved_within(const Scene& s, const Rational& bound) {
  Scene out = s;
  for (Robot& r : out.robots) {
    const int a = *rc::gen::inRange(-8, 9), b = *rc::gen::inRange(-8, 9);
    if (a == 0 && b == 0) continue;
    const Rational k = bound * Rational(9, 10) / (std::abs(a) + std::abs(b));
    r.center = Point2{r.center.x + k * a, r.center.y + k * b};
  }
  return out;
}

}  // namespace

TEST_CASE("properties: the margin's bounds are what they claim", "[property][margin][slow]") {
  property(
      "margin: breaking perturbations escape, smaller moves keep the cage, growth keeps it", 3,
      [] {
        const Scene scene = ring_cage();
        const MarginOptions options = quick();
        const MarginReport r = robustness_margin(scene, options);
        RC_PRE(r.lower.has_value() && *r.lower > 0);
        if (r.breaking) {
          RC_ASSERT(r.witness.has_value());
          RC_ASSERT(validate_witness(*r.breaking, *r.witness, r.breaking->threshold).valid);
          for (std::size_t i = 0; i < scene.robots.size(); ++i) {
            const Point2 a = scene.robots[i].center, b = r.breaking->robots[i].center;
            // Plain Rationals: RC_ASSERT keeps its operands, and GMP's expression templates
            // would point at temporaries gone by then.
            const Rational moved = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
            const Rational bound = *r.upper * *r.upper;
            RC_ASSERT(moved <= bound);
          }
          const bool ordered = *r.lower < *r.upper;
          RC_ASSERT(ordered);
        }
        // Moves below the lower bound: the moved discs contain the shrunk ones' free space, so
        // an escape here would be a wrong caged of the shrunk scene.
        RC_ASSERT(verify(moved_within(scene, *r.lower), options.verify).verdict !=
                  Verdict::Escapes);
        Scene grown = scene;
        const std::size_t i = *rc::gen::inRange<std::size_t>(0, scene.robots.size());
        grown.robots[i].radius += Rational(1, 64);
        grown.robots.push_back(Robot{{Rational(6), Rational(6)}, Rational(1, 2)});
        const Verdict v = verify(shrunk_robots(grown, *r.lower), options.verify).verdict;
        RC_ASSERT(v != Verdict::Escapes);
      },
      20);
}
