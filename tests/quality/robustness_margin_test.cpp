// The robustness margin (quality/robustness_margin): hand-checked on a square annulus around a
// robot of radius 1/2 in its 2x2 hole. The object spins, so its reference point reaches the disc
// of radius sqrt(2) (1/2 + s) about the robot when the robot is shrunk by s, and |c| + sqrt(2)/2
// when the robot's centre is moved to c: with threshold 3/4, every shrink up to
// 3/(4 sqrt 2) - 1/2 = 0.0303 keeps the cage and every move beyond 3/4 - sqrt(2)/2 = 0.0429 breaks
// it.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/quality/robustness_margin.hpp>

#include "quality/perturbation_candidates.hpp"
#include "support/data_scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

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

MarginOptions quick(int steps, int max_arcs = 512) {
  MarginOptions o;
  o.steps = steps;
  o.verify.max_arcs = max_arcs;
  o.verify.time_limit = 1e6;  // the arc limit decides, not the machine's speed
  o.time_budget = 1e6;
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

namespace {

// A square of side 2 (width 2) in a ring of four unit robots at distance 5/2: adjacent robots
// leave a gap of 5/2 sqrt 2 - 2 between their discs, and the square passes a gap between two
// discs exactly when the gap is at least its width (Strang's slit argument; touching allowed).
// Shrinking every robot by delta widens each gap by 2 delta, and moving two neighbours apart by
// delta each does the same: both margins are m = 1 - (5/4 sqrt 2 - 1) = 2 - 5/4 sqrt 2 = 0.2322.
Scene ring_of_four() {
  return parse_scene(
      "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\n"
      "robots:\n  - {center: [\"5/2\", 0], radius: 1}\n  - {center: [0, \"5/2\"], radius: 1}\n"
      "  - {center: [\"-5/2\", 0], radius: 1}\n  - {center: [0, \"-5/2\"], radius: 1}\n",
      "ring.yaml");
}

// m <= x, exactly: 2 - x <= 5/4 sqrt 2, both sides positive.
bool at_least_ring_margin(const Rational& x) {
  const Rational a = (2 - x) / Rational(5, 4);
  return x >= 2 || a * a <= 2;
}

}  // namespace

TEST_CASE("a ring of four: the bracket holds 2 - 5/4 sqrt 2 within 5%", "[margin]") {
  MarginOptions o = quick(20, 1024);
  const MarginReport r = robustness_margin(ring_of_four(), o);
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  CHECK_FALSE(at_least_ring_margin(*r.lower));
  CHECK(at_least_ring_margin(*r.upper));
  CHECK(to_double((*r.upper - *r.lower) / *r.upper) <= 0.05);
  // The breaking perturbation moves two neighbours apart by at most `upper` each.
  REQUIRE(r.breaking);
  for (std::size_t i = 0; i < 4; ++i) {
    const Point2 a = ring_of_four().robots[i].center, b = r.breaking->robots[i].center;
    CHECK((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) <= *r.upper * *r.upper);
  }
  CHECK(validate_witness(*r.breaking, *r.witness, r.breaking->threshold).valid);
  // It gives first at 45 degrees to the gap, the square's sides parallel to its way out.
  REQUIRE(r.critical);
  CHECK(std::fmod(r.critical->theta * 180 / M_PI + 1, 90.0) == Approx(46.0).margin(1.0));
}

TEST_CASE("one robot of the ring alone may drift twice the common margin", "[margin][slow]") {
  MarginOptions o = quick(20, 1024);
  o.tolerance = 0.25;  // a wide bracket: near the critical margin each verify is slow
  o.per_robot = true;
  const MarginReport r = robustness_margin(ring_of_four(), o);
  REQUIRE(r.robots.size() == 4);
  for (const RobotMargin& m : r.robots) {
    CHECK(m.without == Verdict::Escapes);  // each robot is essential
    REQUIRE(m.lower);
    REQUIRE(m.upper);
    // Shrinking one robot widens its two gaps by delta each: its own margin is 2 m.
    CHECK_FALSE(at_least_ring_margin(*m.lower / 2));
    CHECK(at_least_ring_margin(*m.upper / 2));
  }
}

TEST_CASE("one robot alone moves out of its own escape's way, not only in fixed directions",
          "[margin]") {
  // The ring of four turned by the angle with cosine 12/13 (the margins do not change): a robot
  // alone widens its gap to a neighbour fastest moving straight away from it, 22.4 degrees off
  // every one of the eight fixed directions (cos 22.4 deg = 0.925: at least 2 m / 0.925 = 1.08
  // times its margin that way), and that is where its own escape passes it.
  const Scene turned = parse_scene(
      "object:\n  vertices: [[\"7/13\", \"17/13\"], [\"-17/13\", \"7/13\"], "
      "[\"-7/13\", \"-17/13\"], [\"17/13\", \"-7/13\"]]\n"
      "robots:\n  - {center: [\"30/13\", \"25/26\"], radius: 1}\n"
      "  - {center: [\"-25/26\", \"30/13\"], radius: 1}\n"
      "  - {center: [\"-30/13\", \"-25/26\"], radius: 1}\n"
      "  - {center: [\"25/26\", \"-30/13\"], radius: 1}\n",
      "turned-ring.yaml");
  MarginOptions o = quick(20, 1024);
  o.tolerance = 0.02;
  o.per_robot = true;
  const MarginReport r = robustness_margin(turned, o);
  REQUIRE(r.robots.size() == 4);
  for (const RobotMargin& m : r.robots) {
    REQUIRE(m.lower);
    REQUIRE(m.upper);
    CHECK_FALSE(at_least_ring_margin(*m.lower / 2));
    CHECK(at_least_ring_margin(*m.upper / 2));
    CHECK_FALSE(at_least_ring_margin(*m.upper / Rational(107, 50)));  // within 7% of 2 m
  }
}

TEST_CASE("walls that may be off: the square in a box keeps its cage up to sqrt 2 - 1",
          "[margin]") {
  // A square of side 2 in a 4x4 box of walls 1 thick, threshold 2: with the walls eroded by
  // delta its reference point reaches sqrt 2 (1 + delta), beyond 2 exactly when
  // delta > sqrt 2 - 1 = 0.4142.
  const Scene box = parse_scene(
      "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\nrobots: []\nobstacles:\n"
      "  - vertices: [[-3, -3], [3, -3], [3, -2], [-3, -2]]\n"
      "  - vertices: [[-3, 2], [3, 2], [3, 3], [-3, 3]]\n"
      "  - vertices: [[-3, -2], [-2, -2], [-2, 2], [-3, 2]]\n"
      "  - vertices: [[2, -2], [3, -2], [3, 2], [2, 2]]\nthreshold: 2\n",
      "box.yaml");
  MarginOptions o = quick(20, 1024);
  o.obstacles = true;
  const MarginReport r = robustness_margin(box, o);
  REQUIRE(r.lower);
  CHECK(2 * (1 + *r.lower) * (1 + *r.lower) <= 4);
  CHECK(to_double(*r.lower) >= 0.95 * 0.41421);
  CHECK(r.obstacles);
  CHECK_FALSE(r.upper);  // no robots to move
  // Without --obstacles the walls are exact, and the box without robots cages whatever robots
  // there are not: the lower bound is the largest shrink there is (none).
  o.obstacles = false;
  CHECK(*robustness_margin(box, o).lower == 0);
}

TEST_CASE("an escape between two robots keeps its clearance until they touch the square",
          "[margin]") {
  // Robots of radius 1/2 at (+-2.2, 0) leave 0.7 to the square's sides: grown by up to 0.7 the
  // square still slides out along y (touching allowed), grown by more a robot overlaps it.
  const Scene s = parse_scene(
      "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\nrobots:\n"
      "  - {center: [2.2, 0], radius: 0.5}\n  - {center: [-2.2, 0], radius: 0.5}\n",
      "two.yaml");
  const MarginReport r = robustness_margin(s, quick(20));
  REQUIRE(r.clearance);
  CHECK(r.clearance->lower <= Rational(7, 10));
  REQUIRE(r.clearance->upper);
  CHECK(*r.clearance->upper >= Rational(7, 10));
  CHECK(r.clearance->upper_verdict == Verdict::Invalid);
  CHECK(to_double((*r.clearance->upper - r.clearance->lower) / *r.clearance->upper) <= 0.05);
  CHECK(validate_witness(grown_robots(s, r.clearance->lower), r.clearance->witness, std::nullopt)
            .valid);
}

namespace {

// A square of side 2 in a ring of 24 robots of radius 1/10 on the circle of radius 2 (centres
// about 0.52 apart, gaps 0.32): moving two neighbours apart opens their gap only until each
// reaches its other neighbour (1.37 at most, the square needs 2.2 between centres), and every
// robot moved outwards needs more than 6: the cage breaks only when the ring's halves move
// apart, by about (2.2 - 0.52) / 2 = 0.84 each.
Scene dense_ring() {
  std::ostringstream text;
  text << std::setprecision(7)
       << "expected_verdict: caged\nobject:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\n"
       << "robots:\n";
  for (int k = 0; k < 24; ++k) {
    const double a = k * M_PI / 12;
    text << "  - {center: [" << 2 * std::cos(a) << ", " << 2 * std::sin(a) << "], radius: 0.1}\n";
  }
  return parse_scene(text.str(), "dense-ring.yaml");
}

}  // namespace

TEST_CASE("a dense ring breaks when its halves move apart, far beyond the robots' radius",
          "[margin]") {
  const Scene ring = dense_ring();
  MarginOptions o = quick(20);
  o.tolerance = 0.25;  // the upper end to 25%: its probes near 0.84 are the slow ones
  const MarginReport r = robustness_margin(ring, o);
  REQUIRE(r.lower);
  CHECK(*r.lower < Rational(1, 10));  // shrunk by the radius, every robot is gone
  REQUIRE(r.upper);
  CHECK(to_double(*r.upper) > 0.6);  // twice the radius would not have reached it
  REQUIRE(r.breaking);
  int moved = 0;
  for (std::size_t i = 0; i < ring.robots.size(); ++i) {
    const Point2 a = ring.robots[i].center, b = r.breaking->robots[i].center;
    const Rational d2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    CHECK(d2 <= *r.upper * *r.upper);
    if (d2 > 0) ++moved;
  }
  CHECK(moved == 24);                                // a split moves every robot, a pair two
  CHECK(r.breaking->expected_verdict == "escapes");  // not the file's `caged`
  CHECK(validate_witness(*r.breaking, *r.witness, r.breaking->threshold).valid);
  CHECK(r.note.find("stays below 0.1, the radius of robots[") != std::string::npos);
}

TEST_CASE("a robot in the object's hole does not jump across its body", "[margin]") {
  // The annulus's robot moved by 5/2 to the right would sit outside the annulus and set it free,
  // but only by passing through the body: no such perturbation is tried.
  const Scene s = annulus("inf");
  const Point2 right{Rational(1), Rational(0)};
  CHECK_FALSE(detail::moves_clear_of_object(s, {right}, Rational(5, 2)));
  CHECK_FALSE(detail::moves_clear_of_object(s, {right}, Rational(3, 4)));  // into the wall
  CHECK(detail::moves_clear_of_object(s, {right}, Rational(1, 2)));        // touching it: allowed
  CHECK(detail::moves_clear_of_object(s, {Point2{Rational(0), Rational(0)}}, Rational(5, 2)));
}

TEST_CASE("an escape that starts touching a robot has clearance 0, without a search", "[margin]") {
  // The bar lies against robots[17]: grown by any amount, that robot overlaps it.
  const MarginReport r =
      robustness_margin(test::data_scene("regression/contact-bar-must-rotate.yaml"), quick(20));
  CHECK(r.verdict == Verdict::Escapes);
  REQUIRE(r.clearance);
  CHECK(r.clearance->lower == 0);
  CHECK_FALSE(r.clearance->upper);
  CHECK(r.note.find("robots[17] touches the object at the start") != std::string::npos);
  CHECK(r.verifies == 1);
}

namespace {

// A square of side 2 at the origin, robots at (+-7/5, -2) of radius 1/2 (their discs 1.8 apart)
// and one far above.
Scene slot_scene() {
  return parse_scene(
      "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\n"
      "robots:\n  - {center: [\"7/5\", -2], radius: \"1/2\"}\n"
      "  - {center: [\"-7/5\", -2], radius: \"1/2\"}\n  - {center: [0, 5], radius: \"1/2\"}\n",
      "slot.yaml");
}

// The square sliding straight down by 10.
EscapeWitness slide_down() {
  EscapeWitness down;
  down.poses.push_back(WitnessPose{Point2{Rational(0), Rational(0)}, identity_rotation(), 0.0});
  down.poses.push_back(WitnessPose{Point2{Rational(0), Rational(-10)}, identity_rotation(), 0.0});
  down.splits.push_back(std::numeric_limits<double>::quiet_NaN());
  return down;
}

}  // namespace

TEST_CASE("clearing moves push each robot an escape cuts into away from where it passes",
          "[margin]") {
  // A square of side 2 sliding straight down between robots at (+-7/5, -2) of radius 1/2 (their
  // discs 1.8 apart): it cuts 1/10 into each, from the side, so each moves straight outwards by
  // the whole share; the third robot, far above the path, stays.
  const Scene s = slot_scene();
  const EscapeWitness down = slide_down();
  const auto d = detail::clearing_moves(s, down);
  REQUIRE(d);
  REQUIRE(d->size() == 3);
  CHECK((*d)[0].x == 1);
  CHECK((*d)[0].y == 0);
  CHECK((*d)[1].x == -1);
  CHECK((*d)[1].y == 0);
  CHECK((*d)[2].x == 0);
  CHECK((*d)[2].y == 0);
  // Moved by the depth of the cut, the same slide passes them exactly touching: valid.
  const Scene cleared = detail::moved(s, *d, Rational(1, 10));
  CHECK(validate_witness(cleared, down, std::nullopt).valid);
  // Moved apart from the start, nothing to clear: none.
  CHECK_FALSE(detail::clearing_moves(cleared, down));
}

TEST_CASE("the moves off an escape push each robot just clear of the whole path", "[margin]") {
  // The slot of the test above: the square sliding down cuts 1/10 into each lower robot from
  // the side, so each is pushed straight outwards by 1/10 plus the target; the robot above
  // stays. Moved so, the same slide passes both with the target to spare: valid as it is.
  const Scene s = slot_scene();
  const EscapeWitness down = slide_down();
  const double target = 1e-3;
  const auto m = detail::moves_off_escape(s, down, target);
  REQUIRE(m);
  const auto& [d, delta] = *m;
  REQUIRE(d.size() == 3);
  CHECK(to_double(delta) == Approx(0.1 + target).epsilon(1e-4));
  for (const Point2& u : d) CHECK(u.x * u.x + u.y * u.y <= 1);  // each move at most delta
  CHECK(to_double(d[0].x) == Approx(1).epsilon(1e-5));
  CHECK(to_double(d[1].x) == Approx(-1).epsilon(1e-5));
  CHECK(d[2].x == 0);
  CHECK(d[2].y == 0);
  const Scene cleared = detail::moved(s, d, delta);
  CHECK(validate_witness(cleared, down, std::nullopt).valid);
  // Nothing to clear: none.
  CHECK_FALSE(detail::moves_off_escape(cleared, down, target / 2));
}

TEST_CASE("the bar's shrunk escape shows which robots to move: a bracket far narrower",
          "[margin][slow]") {
  // Shrunk by 0.21 the bar escapes past the robots below it and the end robot on its left:
  // those moved out of its way break the cage near 0.25 (at this arc limit), where the other
  // candidates (pairs apart, all outwards, halves apart, each alone) need 0.33.
  const Scene bar = test::data_scene("examples/bar-rotation-bounded.yaml");
  const MarginReport r = robustness_margin(bar, quick(20));
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  CHECK(*r.lower < *r.upper);
  CHECK(to_double(*r.upper) < 0.27);
  REQUIRE(r.breaking);
  REQUIRE(r.witness);
  CHECK(validate_witness(*r.breaking, *r.witness, r.breaking->threshold).valid);
  for (std::size_t i = 0; i < bar.robots.size(); ++i) {
    const Point2 a = bar.robots[i].center, b = r.breaking->robots[i].center;
    CHECK((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) <= *r.upper * *r.upper);
  }
}

TEST_CASE("the common upper bound is the smallest breaking perturbation any search found",
          "[margin]") {
  // Issue 36, item 3: a square in a U of walls 4 wide, its opening plugged by one robot of
  // radius 1. The common search's first round finds the robot moved straight up (out of the
  // walls' reach, 21/8); the robot's own search finds it moved sideways by 1 (a gap of exactly 2
  // beside it, as wide as the square). The common upper bound is the smaller, the perturbation
  // written is that one, and the note no longer says that moving the robot by its radius need
  // not break the cage.
  const Scene u = test::data_scene("examples/square-plugged-u.yaml");
  MarginOptions o = quick(20);
  const MarginReport common = robustness_margin(u, o);
  REQUIRE(common.upper);
  CHECK(*common.upper > Rational(2));
  CHECK_THAT(common.note, Catch::Contains("need not break the cage"));
  o.per_robot = true;
  const MarginReport r = robustness_margin(u, o);
  REQUIRE(r.upper);
  REQUIRE(r.robots.size() == 1);
  REQUIRE(r.robots[0].upper);
  CHECK(*r.upper == *r.robots[0].upper);
  CHECK(*r.upper == Rational(1));
  REQUIRE(r.upper_robot);
  CHECK(*r.upper_robot == 0);
  CHECK_THAT(r.note, !Catch::Contains("need not break"));
  REQUIRE(r.breaking);
  REQUIRE(r.witness);
  CHECK(validate_witness(*r.breaking, *r.witness, r.breaking->threshold).valid);
  // Moved sideways, not up: the written perturbation is the robot's own.
  CHECK(r.breaking->robots[0].center.y == u.robots[0].center.y);
  CHECK(r.lower == common.lower);
}
