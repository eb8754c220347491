// A witness ends at its first pose beyond the escape radius (issue 19, item 18): a path that
// reaches past it and wanders on is cut there, and stays valid; one that never goes past keeps
// every pose.
#include "witness/witness_end.hpp"

#include <cagecheck/io/scene_file.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cagecheck;

namespace {

const char* kSquareTwoRobots =
    "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\nrobots:\n"
    "  - {center: [2.2, 0], radius: 0.5}\n  - {center: [-2.2, 0], radius: 0.5}\n";

EscapeWitness slides_through(const std::vector<std::pair<int, int>>& points) {
  EscapeWitness w;
  for (const auto& [x, y] : points) {
    if (!w.poses.empty()) w.splits.push_back(std::nan(""));
    w.poses.push_back(WitnessPose{Point2{x, y}, identity_rotation(), 0.0});
  }
  return w;
}

}  // namespace

TEST_CASE("a witness is cut at its first pose beyond the escape radius", "[witness]") {
  const Scene scene = parse_scene(kSquareTwoRobots, "square.yaml");
  // Without a threshold the radius is M + rho = 2.7 + sqrt(2), about 4.11.
  const WitnessValidator validator(scene, std::nullopt);
  EscapeWitness wandering = slides_through({{0, 0}, {0, 10}, {0, 20}, {3, 15}});
  REQUIRE(validator.check(wandering).valid);
  detail::end_at_first_escape(wandering, validator);
  CHECK(wandering.poses.size() == 2);
  CHECK(wandering.poses.back().position == Point2{0, 10});
  CHECK(validator.check(wandering).valid);

  // With threshold 3 the first pose beyond it is (0, 4).
  const WitnessValidator near(scene, Rational(3));
  EscapeWitness steps = slides_through({{0, 0}, {0, 2}, {0, 4}, {0, 6}});
  REQUIRE(near.check(steps).valid);
  detail::end_at_first_escape(steps, near);
  CHECK(steps.poses.size() == 3);
  CHECK(steps.splits.size() == 2);

  // Nothing to cut: only the last pose is beyond.
  EscapeWitness direct = slides_through({{0, 0}, {0, 2}, {0, 9}});
  detail::end_at_first_escape(direct, validator);
  CHECK(direct.poses.size() == 3);
}
