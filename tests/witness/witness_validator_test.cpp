// The independent witness validator (docs/theory.md, "The witness validator"): tampered
// witnesses rejected, turns that sweep through a robot refused, contact decided exactly.
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

#include <cmath>

using namespace cagecheck;
using cagecheck::test::data_scene;

TEST_CASE("the validator rejects tampered witnesses", "[witness][validator]") {
  const Scene scene = data_scene("examples/square-two-robots.yaml");
  // The slice search's witness (several legs); the straight slide would give a single leg.
  VerifyOptions slices_only;
  slices_only.straight_slides = false;
  const VerifyReport r = verify(scene, slices_only);
  REQUIRE(r.witness);
  const EscapeWitness good = *r.witness;
  REQUIRE(good.poses.size() >= 3);

  SECTION("a pose nudged into a robot") {
    EscapeWitness w = good;
    const std::size_t mid = w.poses.size() / 2;
    // Put the reference point on the first robot's centre: the object covers it there.
    w.poses[mid].position = scene.robots[0].center;
    const WitnessCheck c = validate_witness(scene, w, std::nullopt);
    CHECK_FALSE(c.valid);
    CHECK(c.problem.find("leg") != std::string::npos);
  }
  SECTION("a path that stops short") {
    EscapeWitness w = good;
    w.poses.resize(2);
    w.splits.resize(1);
    CHECK_FALSE(validate_witness(scene, w, std::nullopt).valid);
  }
  SECTION("a path that does not start at the file's pose") {
    EscapeWitness w = good;
    w.poses.front().position.x += 1;
    CHECK_FALSE(validate_witness(scene, w, std::nullopt).valid);
  }
  SECTION("a leg that translates and turns at once") {
    EscapeWitness w = good;
    w.poses[1].rotation = rotation_near(0.5, 1e-6);
    w.poses[1].theta = w.poses[1].rotation.angle_estimate();
    CHECK_FALSE(validate_witness(scene, w, std::nullopt).valid);
  }
  SECTION("a rotation that is not exact") {
    EscapeWitness w = good;
    w.poses[1].rotation.cos = Rational(1, 2);
    w.poses[1].rotation.sin = Rational(1, 2);
    CHECK_FALSE(validate_witness(scene, w, std::nullopt).valid);
  }
}

TEST_CASE("the validator refuses a turn in place that sweeps through a robot",
          "[witness][validator]") {
  // A bar of length 4 with a robot just above one end: turning by 90 degrees in place hits it.
  const Scene scene = parse_scene(R"(object: {vertices: [[-2,-0.1],[2,-0.1],[2,0.1],[-2,0.1]]}
robots:
  - {center: [1.5, 0.7], radius: 0.5}
)",
                                  "bar.yaml");
  EscapeWitness w;
  w.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
  const ExactRotation quarter = rotation_near(M_PI / 2, 1e-9);
  w.poses.push_back(WitnessPose{scene.reference, quarter, M_PI / 2});
  w.splits.push_back(M_PI / 4);
  w.poses.push_back(
      WitnessPose{Point2{scene.reference.x + 100, scene.reference.y}, quarter, M_PI / 2});
  w.splits.push_back(std::nan(""));
  const WitnessCheck c = validate_witness(scene, w, std::nullopt);
  CHECK_FALSE(c.valid);
  CHECK(c.problem.find("turning in place") != std::string::npos);
}

TEST_CASE("the validator decides contact exactly: touching passes, 1e-13 closer does not",
          "[witness][validator]") {
  // The square [-1,1]^2 slides 100 units along +x under a robot (or over an obstacle's edge)
  // whose distance to the top edge is exactly r (touching: free) or 1e-13 less (a collision).
  // The validator's floating-point box cull must leave both to the exact test.
  auto slide = [](const std::string& extra) {
    const Scene scene =
        parse_scene("object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}\n" + extra, "contact.yaml");
    EscapeWitness w;
    w.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
    w.poses.push_back(WitnessPose{Point2{Rational(100), Rational(0)}, identity_rotation(), 0.0});
    w.splits.push_back(std::nan(""));
    return validate_witness(scene, w, Rational(50)).valid;
  };
  CHECK(slide("robots: [{center: [3, 1.5], radius: 0.5}]\n"));
  CHECK_FALSE(slide("robots: [{center: [3, 1.4999999999999], radius: 0.5}]\n"));
  CHECK(
      slide("robots: [{center: [0, 9], radius: 0.5}]\nobstacles: [{vertices: "
            "[[3,1],[5,1],[5,2],[3,2]]}]\n"));
  CHECK_FALSE(
      slide("robots: [{center: [0, 9], radius: 0.5}]\nobstacles: [{vertices: "
            "[[3,0.9999999999999],[5,0.9999999999999],[5,2],[3,2]]}]\n"));
}

TEST_CASE(
    "the validator follows a turn past an obstacle: closer than rho times the angle is "
    "fine, through it is not",
    "[witness][validator]") {
  // A bar of half-length 2 turning by 30 degrees about its centre. An obstacle corner at (0.3, 0.5)
  // stays clear of the bar's sweep (only points within |x| <= 0.3 / cos pass it, at heights up to
  // 0.1 / cos 30 deg = 0.116), but it is far nearer than rho times the angle (2.0 * 0.52 = 1.05),
  // so only the swept corners show the turn is free. An obstacle at (1.2, 0.35) lies in the
  // sweep (the bar's end passes (1.2 cos t, 1.2 sin t), 0.35 = 1.2 sin 17 deg), though the bar
  // clears it at both ends of the turn.
  const auto witness = [](const Scene& scene) {
    EscapeWitness w;
    w.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
    const ExactRotation turned = rotation_near(M_PI / 6, 1e-9);
    w.poses.push_back(WitnessPose{scene.reference, turned, M_PI / 6});
    w.splits.push_back(M_PI / 12);
    // Straight out along the bar's normal at 30 degrees, away from the obstacles above it.
    w.poses.push_back(WitnessPose{
        Point2{scene.reference.x + 50, scene.reference.y - Rational(866, 10)}, turned, M_PI / 6});
    w.splits.push_back(std::nan(""));
    return w;
  };
  const Scene clear = parse_scene(R"(object: {vertices: [[-2,-0.1],[2,-0.1],[2,0.1],[-2,0.1]]}
robots: []
obstacles:
  - vertices: [[0.3, 0.5], [0.3, 3], [-0.3, 3], [-0.3, 0.5]]
)",
                                  "clear.yaml");
  const WitnessCheck ok = validate_witness(clear, witness(clear), std::nullopt);
  INFO(ok.problem);
  CHECK(ok.valid);
  const Scene hit = parse_scene(R"(object: {vertices: [[-2,-0.1],[2,-0.1],[2,0.1],[-2,0.1]]}
robots: []
obstacles:
  - vertices: [[1.2, 0.35], [1.3, 0.35], [1.3, 0.36], [1.2, 0.36]]
)",
                                "hit.yaml");
  const WitnessCheck refused = validate_witness(hit, witness(hit), std::nullopt);
  CHECK_FALSE(refused.valid);
  CHECK(refused.problem.find("turning in place brings the object into obstacles") !=
        std::string::npos);
}
