// The paper's decentralized test (issue 4, first part): hand-checked neighbour pairs and teams.
#include <cagecheck/decentral/crosscheck.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cagecheck;

namespace {

// A square of side 2: A + (-A) is the square [-2, 2]^2, so the largest disc about the origin
// inside it has radius w = 2 (the square's width).
Scene two_robots(const std::string& second_centre) {
  return parse_scene(
      "object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}\nrobots:\n"
      "  - {center: [0, 0], radius: 0.5}\n  - {center: " +
          second_centre + ", radius: 0.5}\n",
      "pair.yaml");
}

}  // namespace

TEST_CASE("a pair exactly as far apart as the square is wide is open only when aligned",
          "[decentral]") {
  // d = (3, 0): at theta, R^T d = (3 cos, -3 sin) has distance 3 cos(theta) - 2 from [-2, 2]^2
  // (for |3 sin| <= 2), which is < 1 = r_i + r_j unless cos(theta) = 1: open exactly at the
  // multiples of 90 degrees (the gap equals the width: touching is free) and closed elsewhere.
  const NeighbourPairTest test(two_robots("[3, 0]"),
                               DecentralOptions{DecentralVariant::Sampled, 1.0});
  const RobotView view{2, Robot{{0, 0}, Rational(1, 2)}, Robot{{3, 0}, Rational(1, 2)},
                       Robot{{3, 0}, Rational(1, 2)}};
  const RobotResult r = test.evaluate(view);
  CHECK_FALSE(r.pair.closed);
  REQUIRE(r.pair.open_orientations.size() == 4);
  CHECK(r.pair.open_orientations[0] == 0.0);
  CHECK(std::abs(r.pair.open_orientations[1] - M_PI / 2) < 1e-9);
  CHECK(test.min_width() == 2.0);
}

TEST_CASE("the min-width gap rule is strict", "[decentral]") {
  const DecentralOptions rule{DecentralVariant::MinWidth, 1.0};
  const NeighbourPairTest test(two_robots("[3, 0]"), rule);
  // |d| = 3 = r_i + r_j + w: not narrower than the object, open.
  CHECK_FALSE(test.evaluate(RobotView{2, Robot{{0, 0}, Rational(1, 2)},
                                      Robot{{3, 0}, Rational(1, 2)}, Robot{{3, 0}, Rational(1, 2)}})
                  .pair.closed);
  CHECK(test.evaluate(RobotView{2, Robot{{0, 0}, Rational(1, 2)}, Robot{{0, 0}, Rational(1, 2)},
                                Robot{{Rational(29, 10), 0}, Rational(1, 2)}})
            .pair.closed);
  // Not along an axis: |(2.1, 2.1)| = 2.97 < 3.
  CHECK(test.evaluate(RobotView{2, Robot{{0, 0}, Rational(1, 2)}, Robot{{0, 0}, Rational(1, 2)},
                                Robot{{Rational(21, 10), Rational(21, 10)}, Rational(1, 2)}})
            .pair.closed);
}

TEST_CASE("condition (A) fails for a robot the object penetrates", "[decentral]") {
  const Scene scene = two_robots("[1.2, 0]");
  const DecentralReport r = decentralized_test(scene);
  CHECK_FALSE(r.closed);
  bool found = false;
  for (const RobotResult& x : r.robots) {
    if (x.robot == 0) {
      CHECK_FALSE(x.clear_of_object);  // its centre is inside the object
      found = true;
    }
  }
  CHECK(found);
}

TEST_CASE("teams: robots in polar order, verdict from every pair", "[decentral]") {
  const Scene four =
      load_scene_file(std::string(CAGECHECK_DATA_DIR) + "/examples/square-four-robots.yaml");
  const DecentralReport sampled = decentralized_test(four);
  REQUIRE(sampled.polar_order.size() == 4);
  // Robots at angles 0, 90, 180, 270 degrees in the file's order.
  CHECK(sampled.polar_order == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK_FALSE(sampled.closed);  // the diagonal gaps open near 45 degrees
  const Scene twenty =
      load_scene_file(std::string(CAGECHECK_DATA_DIR) + "/paper/fig10-twenty-robots.yaml");
  CHECK(decentralized_test(twenty).closed);
  CHECK(decentralized_test(twenty, DecentralOptions{DecentralVariant::MinWidth, 1.0}).closed);
}

TEST_CASE("a false closure of the sampled test: closed at every degree, yet the star escapes",
          "[decentral]") {
  // verify proves this scene escapes (tests/verify_test.cpp); the decentralized test at 1 degree
  // says closed: the counterexample kind the cross-check is for.
  const Scene scene =
      load_scene_file(std::string(CAGECHECK_DATA_DIR) + "/examples/sampling-misses-escape.yaml");
  CHECK(decentralized_test(scene).closed);
  CHECK_FALSE(decentralized_test(scene, DecentralOptions{DecentralVariant::MinWidth, 1.0}).closed);
}

TEST_CASE("the interval filter decides every sample as rationals alone do", "[decentral][filter]") {
  // The filter only skips the rational computation where certified enclosures are clear, so
  // every robot's open orientations must come out identical, on every family (holed and
  // non-convex objects put pairs inside A + (-A), where crossing parity decides).
  DecentralOptions filtered{DecentralVariant::Sampled, 1.0};
  DecentralOptions rational_only = filtered;
  rational_only.interval_filter = false;
  for (const std::string& family : generator_families()) {
    for (std::uint64_t i = 0; i < 8; ++i) {
      const Scene scene = generate_scene(family, 5, i);
      INFO(family << " #" << i);
      const DecentralReport a = decentralized_test(scene, filtered);
      const DecentralReport b = decentralized_test(scene, rational_only);
      CHECK(a.closed == b.closed);
      REQUIRE(a.robots.size() == b.robots.size());
      for (std::size_t k = 0; k < a.robots.size(); ++k) {
        CHECK(a.robots[k].clear_of_object == b.robots[k].clear_of_object);
        CHECK(a.robots[k].pair.open_orientations == b.robots[k].pair.open_orientations);
      }
    }
  }
  // Ties (a pair exactly at the critical distance) go to the rational fallback: the first test
  // of this file, which runs with the filter on.
}

TEST_CASE("the decentralized test's preconditions are checked exactly", "[decentral]") {
  const auto met = [](const std::string& robots, const std::string& name,
                      const std::string& extra = "") {
    const Scene s = parse_scene(
        "object:\n  vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]\n" + extra + "robots:\n" + robots,
        "p.yaml");
    for (const DecentralPrecondition& p : decentral_preconditions(s)) {
      if (p.name == name) return p.met;
    }
    FAIL("no precondition " << name);
    return false;
  };
  const std::string around =
      "  - {center: [3, 0], radius: 1}\n  - {center: [-2, 3], radius: 1}\n  - {center: [-2, -3], "
      "radius: 1}\n";
  CHECK(met(around, "surrounding"));
  CHECK(met(around, "three-robots"));
  CHECK(met(around, "no-obstacles"));
  // The reference exactly on the hull's boundary (between (3, 0) and (-3, 0)) is not surrounded.
  CHECK_FALSE(
      met("  - {center: [3, 0], radius: 1}\n  - {center: [-3, 0], radius: 1}\n  - {center: [0, 3], "
          "radius: 1}\n",
          "surrounding"));
  // Two robots on one ray count as one direction.
  CHECK_FALSE(
      met("  - {center: [3, 0], radius: 1}\n  - {center: [6, 0], radius: 1}\n  - {center: [0, 3], "
          "radius: 1}\n",
          "surrounding"));
  CHECK_FALSE(
      met("  - {center: [3, 0], radius: 1}\n  - {center: [-3, 1], radius: 1}\n", "three-robots"));
  CHECK_FALSE(met(around, "no-obstacles", "obstacles:\n  - vertices: [[9,9],[10,9],[10,10]]\n"));
}

TEST_CASE("a robot inside the object's hole fails a precondition", "[decentral]") {
  const Scene s = parse_scene(
      "object:\n  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n  holes: "
      "[[[-1,-1],[-1,1],[1,1],[1,-1]]]\n  reference: [0, 0]\n"
      "robots:\n  - {center: [0, 0], radius: 0.5}\n  - {center: [5, 0], radius: 1}\n  - {center: "
      "[-4, 4], radius: 1}\n"
      "  - {center: [-4, -4], radius: 1}\n",
      "h.yaml");
  const DecentralReport r = decentralized_test(s);
  CHECK_FALSE(r.preconditions_met());
  CHECK_FALSE(r.preconditions[2].met);
  CHECK(r.preconditions[2].reason.find("robots[0] is inside object.holes[0]") != std::string::npos);
}
