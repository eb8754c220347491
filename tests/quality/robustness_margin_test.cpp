// The robustness margin (quality/robustness_margin): hand-checked on a square annulus around a
// robot of radius 1/2 in its 2x2 hole. The object spins, so its reference point reaches the disc
// of radius sqrt(2) (1/2 + s) about the robot when the robot is shrunk by s, and |c| + sqrt(2)/2
// when the robot's centre is moved to c: with threshold 3/4, every shrink up to
// 3/(4 sqrt 2) - 1/2 = 0.0303 keeps the cage and every move beyond 3/4 - sqrt(2)/2 = 0.0429 breaks
// it.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/quality/robustness_margin.hpp>

#include <catch2/catch.hpp>

using namespace cagecheck;

namespace {

Scene annulus(const std::string& threshold) {
  return parse_scene(
      "object:\n  vertices: [[-2, -2], [2, -2], [2, 2], [-2, 2]]\n"
      "  holes: [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]\n"
      "robots:\n  - {center: [0, 0], radius: \"1/2\"}\nthreshold: " +
          threshold + "\n",
      "annulus.yaml");
}

MarginOptions quick(int steps) {
  MarginOptions o;
  o.steps = steps;
  o.verify.max_arcs = 512;
  o.verify.time_limit = 120;
  return o;
}

}  // namespace

TEST_CASE("shrunk robots: radii reduced, robots no larger dropped", "[margin]") {
  Scene s = annulus("inf");
  s.robots.push_back(Robot{Point2{Rational(5), Rational(0)}, Rational(1, 4)});
  const Scene t = shrunk_robots(s, Rational(1, 4));
  REQUIRE(t.robots.size() == 1);
  CHECK(t.robots[0].radius == Rational(1, 4));
  CHECK(shrunk_robots(s, Rational(0)).robots.size() == 2);
}

TEST_CASE("an escaping scene has no margin to measure", "[margin]") {
  Scene s = annulus("inf");
  s.robots.clear();
  s.robots.push_back(Robot{Point2{Rational(10), Rational(0)}, Rational(1, 2)});
  const MarginReport r = robustness_margin(s, quick(3));
  CHECK(r.verdict == Verdict::Escapes);
  CHECK_FALSE(r.lower);
  CHECK_FALSE(r.upper);
}

TEST_CASE("without a threshold, the robot in the hole may shrink almost away", "[margin]") {
  const MarginReport r = robustness_margin(annulus("inf"), quick(3));
  REQUIRE(r.lower);
  // Bisection on [0, 1/2]: three steps, every one caged.
  CHECK(*r.lower == Rational(7, 16));
  CHECK(r.lower_proof.verdict == Verdict::Caged);
  CHECK_FALSE(r.upper);  // the robot stays in the hole whatever the perturbation tried
}

TEST_CASE("with threshold 3/4 the bracket holds the hand-checked margins", "[margin][slow]") {
  const Scene scene = annulus("3/4");
  const MarginReport r = robustness_margin(scene, quick(5));
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  const Rational lo = *r.lower, hi = *r.upper;
  // No cage claimed beyond the true shrink: 2 (1/2 + lo)^2 <= 9/16.
  CHECK(2 * (Rational(1, 2) + lo) * (Rational(1, 2) + lo) <= Rational(9, 16));
  // No escape claimed below the true move: (3/4 - hi)^2 <= 1/2.
  CHECK((Rational(3, 4) - hi) * (Rational(3, 4) - hi) <= Rational(1, 2));
  CHECK(lo < hi);
  // The shrunk scene is caged, checked again; the breaking scene moves the robot by at most
  // `upper` and escapes along a witness the independent validator accepts.
  CHECK(verify(shrunk_robots(scene, lo), quick(1).verify).verdict == Verdict::Caged);
  REQUIRE(r.breaking);
  REQUIRE(r.witness);
  const Point2 c = r.breaking->robots[0].center;
  CHECK(c.x * c.x + c.y * c.y <= hi * hi);
  CHECK(validate_witness(*r.breaking, *r.witness, r.breaking->threshold).valid);
}
