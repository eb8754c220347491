// Hand-checked slices (issue 2, item 7). Every expected value below is worked out in a comment.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/slice/free_slice.hpp>

#include <catch2/catch.hpp>

#include "support/hand_checked_scenes.hpp"

using namespace cagecheck;
using cagecheck::test::kSquareInFour;

namespace {

Scene scene_from(const std::string& text) {
  return parse_scene(text, "test.yaml");
}

SliceReport slice_at_zero(const Scene& scene) {
  return compute_slice(scene, identity_rotation());
}

// A 4x4 square annulus with a 2x2 hole and a robot of radius 1/2 at the centre of the hole: the
// robot can sit anywhere in the hole shrunk by 1/2, so the reference point moves in
// [-1/2, 1/2]^2: area 1, farthest squared distance 1/2 (the threshold example of issue 3).
const char* kAnnulus = R"(object:
  vertices: [[-2,-2],[2,-2],[2,2],[-2,2]]
  holes: [[[-1,-1],[1,-1],[1,1],[-1,1]]]
robots:
  - {center: [0, 0], radius: 0.5}
)";

}  // namespace

TEST_CASE("a convex object in a ring of four robots has a bounded slice", "[slice]") {
  const SliceReport r = slice_at_zero(scene_from(kSquareInFour));
  CHECK_FALSE(r.penetrating());
  CHECK(r.bounded == Knowledge::Yes);
  CHECK(r.reaches_threshold == Knowledge::No);
  REQUIRE(r.outer.component.area);
  REQUIRE(r.inner.component.area);
  CHECK(*r.outer.component.area == Rational(49, 25));
  CHECK(*r.inner.component.area == Rational(49, 25));
  CHECK(*r.outer.component.farthest_squared == Rational(49, 50));
  CHECK(*r.inner.component.farthest_squared == Rational(49, 50));
}

TEST_CASE("two robots leave the slice unbounded", "[slice]") {
  const SliceReport r =
      slice_at_zero(scene_from(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [2.2, 0], radius: 0.5}
  - {center: [-2.2, 0], radius: 0.5}
)"));
  CHECK(r.bounded == Knowledge::No);
  CHECK(r.reaches_threshold == Knowledge::Yes);
  CHECK_FALSE(r.inner.component.bounded);
}

TEST_CASE("a robot inside the hole of an annulus: holes survive the Minkowski sum",
          "[slice][holes]") {
  const Scene scene = scene_from(kAnnulus);
  const SliceReport r = slice_at_zero(scene);
  CHECK_FALSE(r.penetrating());
  CHECK(r.bounded == Knowledge::Yes);
  REQUIRE(r.inner.component.area);
  CHECK(*r.outer.component.area == 1);
  CHECK(*r.inner.component.area == 1);
  CHECK(*r.outer.component.farthest_squared == Rational(1, 2));
  CHECK(*r.inner.component.farthest_squared == Rational(1, 2));
  // A quarter turn is exact and the scene is symmetric: the same slice.
  const SliceReport turned = compute_slice(scene, rotation_near(M_PI / 2, 1e-9));
  CHECK(turned.rotation.cos == 0);
  CHECK(*turned.outer.component.area == 1);
}

TEST_CASE("threshold semantics on the annulus: farther than d means strictly",
          "[slice][threshold]") {
  Scene scene = scene_from(kAnnulus);
  scene.threshold = Rational(7, 10);  // sqrt(1/2) = 0.7071... > 0.7
  CHECK(slice_at_zero(scene).reaches_threshold == Knowledge::Yes);
  scene.threshold = Rational(71, 100);
  CHECK(slice_at_zero(scene).reaches_threshold == Knowledge::No);
}

TEST_CASE("a robot penetrating the object at its pose is reported", "[slice]") {
  const SliceReport r =
      slice_at_zero(scene_from(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [1.2, 0], radius: 0.5}
  - {center: [-5, 0], radius: 0.5}
)"));
  REQUIRE(r.penetrations.size() == 1);
  CHECK(r.penetrations[0].element == "robots[0]");
}

TEST_CASE("touching is free: a robot exactly touching the object does not penetrate",
          "[slice][touching]") {
  const SliceReport r =
      slice_at_zero(scene_from(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [1.5, 0], radius: 0.5}
)"));
  CHECK_FALSE(r.penetrating());
  CHECK(r.outer.component.start_free);
  CHECK(r.bounded == Knowledge::No);  // it can move away from the robot
}

// A C-shaped object: the square [-3,3]^2 with the cavity [-2,2]^2 that opens to the outside
// through a slot |x| < w in the top wall (deep concavity). A robot of radius 1/2 sits in the
// cavity; it leaves through the slot, and the object escapes, iff 2w >= 1 (touching is free).
std::string slotted(const std::string& w) {
  return "object:\n  vertices: [[-3,-3],[3,-3],[3,3],[" + w + ",3],[" + w +
         ",2],[2,2],[2,-2],[-2,-2],[-2,2],[-" + w + ",2],[-" + w +
         ",3],[-3,3]]\nrobots:\n  - {center: [0, 0], radius: 0.5}\n";
}

TEST_CASE("a slot exactly as wide as the robot lets it through", "[slice][touching][concave]") {
  const SliceReport exact = slice_at_zero(scene_from(slotted("0.5")));
  CHECK_FALSE(exact.penetrating());
  CHECK(exact.bounded == Knowledge::No);
  const SliceReport narrow = slice_at_zero(scene_from(slotted("0.49")));
  CHECK(narrow.bounded == Knowledge::Yes);
  // Inside the cavity the robot centre keeps 1/2 from the walls: at least the square
  // [-1.5, 1.5]^2 of area 9 is free, and at most that plus the slot's mouth.
  CHECK(*narrow.inner.component.area >= 9);
  CHECK(*narrow.outer.component.area < 10);
  const SliceReport wide = slice_at_zero(scene_from(slotted("0.51")));
  CHECK(wide.bounded == Knowledge::No);
}

TEST_CASE("obstacles alone can bound the slice", "[slice][obstacles]") {
  // A square of side 2 in a box whose inside is [-2,2]^2: the reference point moves in
  // [-1,1]^2, area 4, farthest squared distance 2.
  const SliceReport r =
      slice_at_zero(scene_from(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots: []
obstacles:
  - vertices: [[-3,-3],[3,-3],[3,-2],[-3,-2]]
  - vertices: [[-3,2],[3,2],[3,3],[-3,3]]
  - vertices: [[-3,-2],[-2,-2],[-2,2],[-3,2]]
  - vertices: [[2,-2],[3,-2],[3,2],[2,2]]
)"));
  CHECK(r.bounded == Knowledge::Yes);
  CHECK(*r.outer.component.area == 4);
  CHECK(*r.inner.component.area == 4);
  CHECK(*r.outer.component.farthest_squared == 2);
}

TEST_CASE("an object overlapping an obstacle penetrates it", "[slice][obstacles]") {
  const SliceReport r =
      slice_at_zero(scene_from(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots: []
obstacles:
  - vertices: [[0.5,-3],[3,-3],[3,3],[0.5,3]]
  - vertices: [[1,-3],[3,-3],[3,3],[1,3]]
)"));
  REQUIRE(r.penetrations.size() == 1);
  CHECK(r.penetrations[0].element == "obstacles[0]");  // the second one only touches
}

TEST_CASE("a rigid translation of the whole scene leaves the exact area unchanged",
          "[slice][invariance]") {
  const Scene a = scene_from(kSquareInFour);
  const Scene b = scene_from(R"(object: {vertices: [[9,-8],[11,-8],[11,-6],[9,-6]]}
robots:
  - {center: [12.2, -7], radius: 0.5}
  - {center: [10, -4.8], radius: 0.5}
  - {center: [7.8, -7], radius: 0.5}
  - {center: [10, -9.2], radius: 0.5}
)");
  const ExactRotation r = rotation_near(0.2, 1e-6);
  const SliceReport ra = compute_slice(a, r);
  const SliceReport rb = compute_slice(b, r);
  CHECK(ra.bounded == rb.bounded);
  REQUIRE(ra.outer.component.area.has_value() == rb.outer.component.area.has_value());
  if (ra.outer.component.area) CHECK(*ra.outer.component.area == *rb.outer.component.area);
}
