// The baselines' floating-point collision test (tools/bench/pose_checker.cpp, issue 7) against the
// exact penetration test of `slice` at the same pose: a baseline that answered a different
// question would make the comparison unfair. Away from contact the two must agree; at contact
// (within 1e-6 in x, y or theta) either answer is accepted.
#include "pose_checker.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/slice/free_slice.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace cagecheck;

namespace {

Rational decimal(double v) {
  return *parse_exact_number(std::to_string(std::round(v * 1e6) / 1e6)).value;
}

// The scene with its object (and reference point) moved by (dx, dy): the exact slice at
// `rotation` then tests the object at that pose.
Scene moved(const Scene& scene, const Rational& dx, const Rational& dy) {
  Scene s = scene;
  auto shift = [&](Ring& ring) {
    for (Point2& p : ring) p = Point2{p.x + dx, p.y + dy};
  };
  shift(s.object.outer);
  for (Ring& h : s.object.holes) shift(h);
  s.reference = Point2{s.reference.x + dx, s.reference.y + dy};
  s.reference_given = true;
  return s;
}

}  // namespace

TEST_CASE("the baselines' collision test agrees with the exact one away from contact",
          "[baseline]") {
  const char* files[] = {
      "paper/fig11-four-robots-closed.yaml", "paper/fig11-four-robots-searching.yaml",
      "examples/bar-rotation-bounded.yaml",  "examples/annulus-robot-in-hole.yaml",
      "examples/box-of-obstacles.json",      "crosscheck/false-closure-nonconvex-seed1-26.yaml"};
  std::mt19937 random(12345);
  for (const char* f : files) {
    const Scene scene = load_scene_file(std::string(CAGECHECK_DATA_DIR) + "/" + f);
    const bench::PoseChecker checker(scene);
    std::uniform_real_distribution<double> offset(-0.6 * checker.rho(), 0.6 * checker.rho());
    std::uniform_real_distribution<double> turn(-M_PI, M_PI);
    int free_poses = 0, blocked_poses = 0;
    for (int k = 0; k < 60; ++k) {
      const Rational dx = decimal(offset(random)), dy = decimal(offset(random));
      const ExactRotation rotation = rotation_near(turn(random), 1e-9);
      const double theta = rotation.angle_estimate();
      const double x = to_double(scene.reference.x + dx), y = to_double(scene.reference.y + dy);
      const bool exact_free =
          !compute_slice(moved(scene, dx, dy), rotation, SliceOptions{4, 4}).penetrating();
      const bool checker_free = checker.free(x, y, theta);
      (exact_free ? free_poses : blocked_poses) += 1;
      if (exact_free == checker_free) continue;
      bool at_contact = false;
      for (double e : {-1e-6, 1e-6}) {
        at_contact = at_contact || checker.free(x + e, y, theta) == exact_free ||
                     checker.free(x, y + e, theta) == exact_free ||
                     checker.free(x, y, theta + e) == exact_free;
      }
      INFO(f << ": pose (" << x << ", " << y << ", " << theta << "), exact free " << exact_free);
      CHECK(at_contact);
    }
    INFO(f);
    CHECK(blocked_poses > 0);  // the poses test something: some collide ...
    CHECK(free_poses + blocked_poses == 60);
  }
}

TEST_CASE("the baselines' collision test sees an obstacle held inside the object", "[baseline]") {
  // No edges cross when the small obstacle lies wholly inside the object, or the object inside a
  // large obstacle: only the containment test can tell.
  const Scene scene = parse_scene(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots: [{center: [0, 3], radius: 0.5}]
obstacles:
  - {vertices: [[5,5],[5.2,5],[5.2,5.2],[5,5.2]]}
  - {vertices: [[-20,-20],[-10,-20],[-10,-10],[-20,-10]]}
)",
                                  "contain.yaml");
  const bench::PoseChecker checker(scene);
  CHECK(checker.free(0, 0, 0));
  CHECK_FALSE(checker.free(5.1, 5.1, 0));  // the small obstacle inside the object
  CHECK_FALSE(checker.free(5.1, 5.1, 0.7));
  CHECK_FALSE(checker.free(-15, -15, 0.2));  // the object inside the large obstacle
  CHECK(checker.free(7.5, 5.1, 0.0));        // beside the small obstacle, clear of it
  CHECK_FALSE(checker.free(0, 2.4, 0));      // the robot's disc reaches into the object
  CHECK(checker.free(0, 1.4, 0));            // and touches nothing here (gap 0.1)
}
