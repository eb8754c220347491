// The escape energy (quality/escape_energy), hand-checked: a unit square resting in a U of walls
// two high needs its centre of mass lifted by exactly 2 to get over a wall (it must cross the
// wall's top face, as wide as itself, lying flat on it); on a floor with no wall on one side it
// slides out level (E* = 0); caged, no energy frees it. The ceiling's lower bound must hold
// against an escape RRT-Connect finds on its own (tests/closure/rrt_witness_test.cpp's planner).
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/quality/escape_energy.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

using namespace cagecheck;

namespace {

Scene u_of_walls(const std::string& height) {
  return parse_scene(
      "object:\n  vertices: [[-0.5, 0], [0.5, 0], [0.5, 1], [-0.5, 1]]\nrobots: []\nobstacles:\n"
      "  - vertices: [[-3, -1], [3, -1], [3, 0], [-3, 0]]\n"
      "  - vertices: [[-3, 0], [-2, 0], [-2, " +
          height + "], [-3, " + height +
          "]]\n"
          "  - vertices: [[2, 0], [3, 0], [3, " +
          height + "], [2, " + height + "]]\n",
      "u.yaml");
}

// Limits that do not depend on the machine's speed: an arc limit, no time limit (under the
// sanitizers a 20 s limit once ended verifies early and widened a bracket).
EnergyOptions deterministic() {
  EnergyOptions o;
  o.verify.time_limit = 1e6;
  o.verify.max_arcs = 1024;
  o.time_budget = 1e6;
  return o;
}

}  // namespace

TEST_CASE("a square in a U of walls two high needs a rise of 2 to get out", "[energy]") {
  const Scene u = u_of_walls("2");
  const EnergyReport r = escape_energy(u, deterministic());
  CHECK(r.verdict == Verdict::Escapes);
  CHECK(r.center_of_mass == Point2{Rational(0), Rational(1, 2)});
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  CHECK(*r.lower <= 2);
  CHECK(*r.upper >= 2);
  CHECK(to_double((*r.upper - *r.lower) / *r.upper) <= 0.05);
  // The upper bound is the rise of a witness the validator accepts, its peak at `peak`.
  REQUIRE(r.witness);
  const Scene centered = centered_on_mass(u);
  CHECK(validate_witness(centered, *r.witness, centered.threshold).valid);
  CHECK(witness_rise(*r.witness, Point2{Rational(0), Rational(1)}) == *r.upper);
  CHECK(r.witness->poses[r.peak].position.y - Rational(1, 2) == *r.upper);
  // Gravity's length scales the energies (per unit mass), not the heights.
  EnergyOptions strong = deterministic();
  strong.gravity = Point2{Rational(0), Rational(-981, 100)};
  const EnergyReport s = escape_energy(u, strong);
  REQUIRE(s.lower);
  REQUIRE(s.upper);
  CHECK(*s.lower <= Rational(981, 50));
  CHECK(*s.upper >= Rational(981, 50));
}

TEST_CASE("gravity sideways: the square slides out of the U's open top level with its start",
          "[energy]") {
  EnergyOptions o = deterministic();
  o.gravity = Point2{Rational(-1), Rational(0)};  // pulls along -x: up is +x
  const EnergyReport r = escape_energy(u_of_walls("2"), o);
  // Out of the top (along y, level in x) without moving in +x: E* = 0.
  CHECK(r.zero);
  CHECK(*r.upper == 0);
}

TEST_CASE("a square on a floor open to one side escapes without rising", "[energy]") {
  const Scene floor = parse_scene(
      "object:\n  vertices: [[-0.5, 0], [0.5, 0], [0.5, 1], [-0.5, 1]]\nrobots: []\nobstacles:\n"
      "  - vertices: [[-3, -1], [3, -1], [3, 0], [-3, 0]]\n"
      "  - vertices: [[-3, 0], [-2, 0], [-2, 2], [-3, 2]]\n",
      "floor.yaml");
  const EnergyReport r = escape_energy(floor, deterministic());
  CHECK(r.zero);
  REQUIRE(r.upper);
  CHECK(*r.upper == 0);
  CHECK(*r.lower == 0);
}

TEST_CASE("a caged object needs infinite energy; zero gravity is refused", "[energy]") {
  const EnergyReport r = escape_energy(test::data_scene("examples/annulus-robot-in-hole.yaml"));
  CHECK(r.infinite);
  CHECK_FALSE(r.upper);
  EnergyOptions none;
  none.gravity = Point2{Rational(0), Rational(0)};
  CHECK_THROWS_AS(escape_energy(test::data_scene("examples/square-two-robots.yaml"), none),
                  std::invalid_argument);
}

TEST_CASE("a threshold measured at the centre of mass may disagree with verify's, and says so",
          "[energy]") {
  // A plate around a peg, reference point (1/2, 0), threshold 9/10: the reference point gets 9/10
  // away by turning (verify: escapes), the centre of mass (0, 0) only 0.4 sqrt 2 (caged).
  const Scene peg = test::data_scene("regression/peg-in-square-hole-decidable.yaml");
  REQUIRE(verify(peg).verdict == Verdict::Escapes);
  const EnergyReport r = escape_energy(peg);
  CHECK(r.infinite);
  CHECK(r.note.find("threshold is measured at the center of mass") != std::string::npos);
  // Where the reference point is the centre of mass already, nothing is said.
  const EnergyReport well = escape_energy(test::data_scene("examples/square-in-a-well.yaml"));
  CHECK(well.note.find("threshold is measured") == std::string::npos);
}

TEST_CASE("a centre of mass given in the file is where the energy is measured", "[energy][slow]") {
  // The same U, its centre of mass given 1/4 above the centroid (a top-heavy square): rolled
  // over in the U (a rise of about 0.15 over a corner), it lies on the wall with its centre of
  // mass 1/4 above the wall's top instead of 3/4: a rise of 3/2, not 2, so the lower bound must
  // stay at or below 3/2, and the search finds an escape below 2.
  Scene u = u_of_walls("2");
  u.center_of_mass = Point2{Rational(0), Rational(3, 4)};
  const EnergyReport r = escape_energy(u, deterministic());
  CHECK(r.center_of_mass == Point2{Rational(0), Rational(3, 4)});
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  CHECK(*r.lower <= Rational(3, 2));
  CHECK(*r.upper < 2);
  CHECK(to_double((*r.upper - *r.lower) / *r.upper) <= 0.05);
}

TEST_CASE("the keyhole plate turns and slides off its bar without rising: zero, not a bracket",
          "[energy][slow]") {
  // The plate turns a quarter about its centre of mass (0, -2/79), which puts its channel
  // (0.2 wide) around the bar (0.1 thick), and slides off sideways: no rise at all. The escapes
  // verify finds wander up and down in the cavity; held down to the start's height, one of them
  // is still valid, which proves E* = 0 where the bisection alone ended at [0, 8.6e-7].
  const Scene plate = test::data_scene("regression/keyhole-plate.yaml");
  const EnergyReport r = escape_energy(plate, deterministic());
  CHECK(r.zero);
  REQUIRE(r.upper);
  CHECK(*r.upper == 0);
  REQUIRE(r.witness);
  const Scene centered = centered_on_mass(plate);
  CHECK(validate_witness(centered, *r.witness, centered.threshold).valid);
  CHECK(witness_rise(*r.witness, Point2{Rational(0), Rational(1)}) == 0);
  CHECK(r.note.find("held down") != std::string::npos);
}
