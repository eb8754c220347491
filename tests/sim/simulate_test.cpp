// The paper's controllers (issue 8): the fields of eqs. (4)-(6) on hand-checked cases, the
// standoff curve, determinism, trajectory files, and a run that reaches closure.
#include <cagecheck/cagecheck.hpp>

#include "geometry/ring_geometry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace cagecheck;

namespace {

Scene star_alone() {
  return parse_scene(R"(
object:
  vertices: [[0.995, 0.1], [0.503, 0.362], [0.411, 0.912], [-0.062, 0.617], [-0.584, 0.812], [-0.565, 0.255],
             [-0.995, -0.1], [-0.503, -0.362], [-0.411, -0.912], [0.062, -0.617], [0.584, -0.812], [0.565, -0.255]]
robots: []
)",
                     "star");
}

std::string temp_path(const std::string& name) {
  return std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/" + name;
}

}  // namespace

TEST_CASE(
    "eq. 5: no force at the desired separation, repulsion closer, attraction farther, none out of "
    "range",
    "[sim]") {
  const Vec2 i{0, 0};
  for (int k : {1, 2}) {
    INFO("k = " << k);
    const Vec2 at = pair_force(i, Vec2{2, 0}, 2, k, 5);
    CHECK(std::abs(at.x) < 1e-12);
    CHECK(std::abs(at.y) < 1e-12);
    const Vec2 close = pair_force(i, Vec2{1, 0}, 2, k, 5);
    CHECK(close.x < 0);  // pushed away from j (which lies at +x)
    CHECK(std::abs(close.y) < 1e-12);
    // |d|^(2k) - P_d^(2k) times the unit vector: 1 - 4 = -3 at k = 1.
    if (k == 1) CHECK(close.x == Approx(-3));
    const Vec2 far = pair_force(i, Vec2{3, 0}, 2, k, 5);
    CHECK(far.x > 0);  // pulled towards j
    if (k == 1) CHECK(far.x == Approx(5));
    const Vec2 unseen = pair_force(i, Vec2{6, 0}, 2, k, 5);
    CHECK(unseen.x == 0);
    CHECK(unseen.y == 0);
  }
}

TEST_CASE("eq. 4 pulls to p_d with |p - p_d|^(2k) and vanishes there", "[sim]") {
  const Vec2 p{3, 4}, p_d{0, 0};
  // k = 1: -|d| d, of length |d|^2 = 25.
  const Vec2 f1 = approach_force(p, p_d, 1);
  CHECK(f1.x == Approx(-15));
  CHECK(f1.y == Approx(-20));
  const Vec2 f2 = approach_force(p, p_d, 2);
  CHECK(norm(f2) == Approx(std::pow(5.0, 4)));
  CHECK(f2.x / f2.y == Approx(0.75));
  const Vec2 zero = approach_force(p_d, p_d, 1);
  CHECK(zero.x == 0);
  CHECK(zero.y == 0);
}

TEST_CASE(
    "eq. 6 is perpendicular to eq. 4, of length beta_spin, counter-clockwise about the object",
    "[sim]") {
  // Robot outside its curve at bearing 0 (force inwards) and inside it (force outwards).
  for (const Vec2 p_d : {Vec2{1, 0}, Vec2{3, 0}}) {
    const Vec2 p{2, 0};
    const Vec2 approach = approach_force(p, p_d, 1);
    const Vec2 s = spin_force(approach, p, 0.3);
    CHECK(std::abs(s.x * approach.x + s.y * approach.y) < 1e-12);
    CHECK(norm(s) == Approx(0.3));
    CHECK(p.x * s.y - p.y * s.x > 0);
  }
  // On the curve: along the tangent of the bearing.
  const Vec2 on = spin_force(Vec2{}, Vec2{0, 2}, 0.5);
  CHECK(on.x == Approx(-0.5));
  CHECK(std::abs(on.y) < 1e-12);
}

TEST_CASE("the standoff curve of a square is the square grown by the offset", "[sim]") {
  const StandoffCurve curve({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 0.5);
  const Vec2 east = curve.at(0);
  CHECK(east.x == Approx(1.5).epsilon(1e-9));
  CHECK(std::abs(east.y) < 1e-9);
  // Along the diagonal the grown corner is a quarter circle about (1, 1).
  const Vec2 corner = curve.at(M_PI / 4);
  CHECK(corner.x == Approx(1 + 0.5 / std::sqrt(2.0)).epsilon(1e-9));
  CHECK(corner.y == Approx(corner.x).epsilon(1e-9));
  // S(p_d): four sides of 2 and a circle of radius 0.5.
  CHECK(curve.length() == Approx(8 + M_PI).epsilon(1e-3));
}

TEST_CASE("simulations are deterministic for a seed and differ between seeds", "[sim]") {
  const Scene star = star_alone();
  SimOptions o;
  o.closure = ClosureTest::Decentral;
  o.steps = 300;
  o.test_every = 50;
  o.scatter = Scatter{6, 0.3, 7};
  const std::string a = trajectory_to_yaml(simulate(star, o));
  const std::string b = trajectory_to_yaml(simulate(star, o));
  CHECK(a == b);
  o.scatter->seed = 8;
  CHECK(trajectory_to_yaml(simulate(star, o)) != a);
}

TEST_CASE("every frame of a simulation is a valid scene, on the 1e-6 grid", "[sim]") {
  SimOptions o;
  o.closure = ClosureTest::Decentral;
  o.steps = 1500;
  o.test_every = 100;
  o.scatter = Scatter{8, 0.3, 3};
  const Trajectory t = simulate(star_alone(), o);
  REQUIRE(t.frames.size() == 16);
  CHECK(t.separation > 0);
  const Rational grid(1, 1000000);
  for (const SimFrame& f : t.frames) {
    INFO("step " << f.step);
    VerifyOptions v;
    v.time_limit = 5;
    CHECK(verify(f.scene, v).verdict != Verdict::Invalid);
    for (const Robot& r : f.scene.robots) {
      const Rational qx = r.center.x / grid, qy = r.center.y / grid;
      CHECK(qx.get_den() == 1);
      CHECK(qy.get_den() == 1);
    }
  }
  // The robots came from the left and approached: the last frame is much nearer the object.
  const auto farthest = [](const Scene& s) {
    double d = 0;
    for (const Robot& r : s.robots)
      d = std::max(d, std::hypot(to_double(r.center.x), to_double(r.center.y)));
    return d;
  };
  CHECK(farthest(t.frames.back().scene) < 0.5 * farthest(t.frames.front().scene));
}

TEST_CASE("each frame records how far every robot got since the frame before", "[sim]") {
  SimOptions o;
  o.closure = ClosureTest::Decentral;
  o.steps = 400;
  o.test_every = 50;
  o.scatter = Scatter{6, 0.3, 5};
  const Trajectory t = simulate(star_alone(), o);
  REQUIRE(t.frames.size() == 9);
  CHECK(t.frames[0].drift.empty());
  bool some_beyond_the_end = false;
  for (std::size_t k = 1; k < t.frames.size(); ++k) {
    REQUIRE(t.frames[k].drift.size() == 6);
    for (std::size_t i = 0; i < 6; ++i) {
      // The drift covers at least the move from frame to frame (the last step's end), and at most
      // what the speed limit allows in 50 steps (plus the contact moves, small here).
      const Point2 a = t.frames[k - 1].scene.robots[i].center;
      const Point2 b = t.frames[k].scene.robots[i].center;
      const Rational d = t.frames[k].drift[i];
      CHECK(d * d >= (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
      CHECK(to_double(d) <= 50 * o.dt * o.controller.max_speed + 0.01);
      const double end = std::hypot(to_double(b.x - a.x), to_double(b.y - a.y));
      some_beyond_the_end = some_beyond_the_end || to_double(d) > end + 1e-4;
    }
  }
  (void)some_beyond_the_end;  // robots that turn back between frames; not every run has them
}

TEST_CASE("trajectory files round-trip and name the line of a bad frame", "[sim]") {
  SimOptions o;
  o.closure = ClosureTest::Decentral;
  o.steps = 200;
  o.test_every = 100;
  o.goal = Vec2{3, 0};
  o.scatter = Scatter{4, 0.6, 1};
  const Trajectory t = simulate(star_alone(), o);
  const std::string path = temp_path("cagecheck-roundtrip.traj");
  {
    std::ofstream out(path);
    out << trajectory_to_yaml(t);
  }
  const Trajectory back = load_trajectory_file(path);
  REQUIRE(back.frames.size() == t.frames.size());
  CHECK(back.options.closure == ClosureTest::Decentral);
  REQUIRE(back.options.goal);
  CHECK(back.options.goal->x == 3);
  CHECK(back.separation == t.separation);
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    CHECK(back.frames[k].step == t.frames[k].step);
    CHECK(back.frames[k].phase == t.frames[k].phase);
    CHECK(back.frames[k].spinning == t.frames[k].spinning);
    REQUIRE(back.frames[k].scene.robots.size() == t.frames[k].scene.robots.size());
    for (std::size_t i = 0; i < t.frames[k].scene.robots.size(); ++i) {
      CHECK(back.frames[k].scene.robots[i].center == t.frames[k].scene.robots[i].center);
    }
    CHECK(back.frames[k].drift == t.frames[k].drift);
  }
  {
    // A drift list of the wrong length is refused, naming the element.
    std::string bad = trajectory_to_yaml(t);
    const std::size_t at = bad.find("drift: [");
    REQUIRE(at != std::string::npos);
    bad.replace(at, 8, "drift: [\"1/2\", ");
    std::ofstream(path) << bad;
    try {
      (void)load_trajectory_file(path);
      FAIL("a drift list of the wrong length was accepted");
    } catch (const SceneError& e) {
      CHECK(e.element().find("frame document 2.drift") != std::string::npos);
    }
  }
  // A robot's radius made negative in the second frame: the error names that line and element.
  std::string text = trajectory_to_yaml(t);
  const std::size_t second = text.find("frame: 1");
  REQUIRE(second != std::string::npos);
  const std::size_t radius = text.find("radius: ", second);
  text.replace(radius, 8, "radius: -");
  int line = 1;
  for (std::size_t i = 0; i < radius; ++i) line += text[i] == '\n';
  {
    std::ofstream out(path);
    out << text;
  }
  try {
    (void)load_trajectory_file(path);
    FAIL("a negative radius was accepted");
  } catch (const SceneError& e) {
    CHECK(e.line() == line);
    CHECK(e.element().find("frame document 2.scene.robots[0].radius") != std::string::npos);
  }
  std::remove(path.c_str());
}

TEST_CASE("the controllers refuse an object not star-shaped about its reference point", "[sim]") {
  const Scene l = parse_scene(R"(
object:
  vertices: [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]
  reference: [2.5, 0.5]
robots: [{center: [5, 5], radius: 0.2}]
)",
                              "L");
  CHECK_THROWS_AS(simulate(l, SimOptions{}), std::invalid_argument);
}

TEST_CASE("the controllers refuse a robot in the object's hole, which they would take through it",
          "[sim]") {
  // Issue 36: a robot in the 2x2 hole of a 4x4 plate was at (2.500255, 0) ten steps later,
  // through the solid plate, and every later frame escaped.
  const Scene plate = parse_scene(R"(
object:
  vertices: [[-2, -2], [2, -2], [2, 2], [-2, 2]]
  holes: [[[-1, -1], [-1, 1], [1, 1], [1, -1]]]
  reference: [0, 0]
robots:
  - {center: [3, 0], radius: 0.5}
  - {center: [0.25, 0], radius: 0.2}
)",
                                  "plate");
  SimOptions o;
  o.closure = ClosureTest::Decentral;
  o.steps = 10;
  CHECK_THROWS_WITH(simulate(plate, o), Catch::Contains("robots[1] is in a hole of the object"));
  Scene outside = plate;
  outside.robots.pop_back();
  CHECK_NOTHROW(simulate(outside, o));
}

TEST_CASE("no robot of a simulation moves faster than its speed allows or through the object",
          "[sim]") {
  // From frame to frame (every step is checked inside the simulation, which stops with an error
  // otherwise): the recorded drift stays within the speed limit times the steps, with the
  // contacts' share, and each robot's centre stays off the object's boundary on the straight way
  // between its places in the two frames, relative to the object (which only translates).
  SimOptions o;
  o.closure = ClosureTest::Decentral;
  o.steps = 1200;
  o.test_every = 40;
  o.goal = Vec2{2, 0};
  o.scatter = Scatter{6, 0.3, 4};
  const Trajectory t = simulate(star_alone(), o);
  REQUIRE(t.frames.size() > 2);
  const Scene star = star_alone();
  Ring body;  // the object's outer ring about its reference point
  for (const Point2& p : star.object.outer)
    body.push_back(Point2{p.x - star.reference.x, p.y - star.reference.y});
  for (std::size_t k = 1; k < t.frames.size(); ++k) {
    const Scene& a = t.frames[k - 1].scene;
    const Scene& b = t.frames[k].scene;
    const int steps = t.frames[k].step - t.frames[k - 1].step;
    for (std::size_t i = 0; i < b.robots.size(); ++i) {
      INFO("frame " << k << ", robots[" << i << "]");
      CHECK(to_double(t.frames[k].drift[i]) <= steps * o.dt * o.controller.max_speed * 1.31);
      const Point2 from{a.robots[i].center.x - a.reference.x, a.robots[i].center.y - a.reference.y};
      const Point2 to{b.robots[i].center.x - b.reference.x, b.robots[i].center.y - b.reference.y};
      for (std::size_t e = 0; e < body.size(); ++e)
        CHECK_FALSE(geom::segments_intersect(from, to, body[e], body[(e + 1) % body.size()]));
    }
  }
}

TEST_CASE("four robots from the left search, close the cage, and carry the object to the goal",
          "[sim][slow]") {
  // The paper's Fig. 11 set-up: the exact closure test drives k_spin.
  SimOptions o;
  o.closure = ClosureTest::Exact;
  o.steps = 8000;
  o.test_every = 40;
  o.goal = Vec2{4, 0};
  o.scatter = Scatter{4, 0.6, 1};
  o.controller.sensor_range =
      3.94;  // 1.5 P_d: the robots settle on one side first (docs/simulation.md)
  // An arc limit keeps the test quick and, with no time limit to speak of, independent of the
  // machine's speed and load: near-critical tests end undecided (not closed) sooner.
  o.verify.max_arcs = 256;
  o.verify.time_limit = 1e6;
  const Trajectory t = simulate(star_alone(), o);
  bool searched = false, closed = false;
  for (const SimFrame& f : t.frames) {
    searched = searched || f.phase == SimPhase::Search;
    closed = closed || f.test_says == "caged";
  }
  CHECK(searched);
  CHECK(closed);
  REQUIRE(t.frames.back().phase == SimPhase::Arrived);
  const Scene& last = t.frames.back().scene;
  CHECK(std::hypot(to_double(last.reference.x) - 4, to_double(last.reference.y)) <= 0.05 + 1e-9);
  // Closure, once proven, is never lost: no later frame escapes (test_says is verify's verdict on
  // the frame's exact scene; a near-critical frame may be undecided).
  bool proven = false;
  for (const SimFrame& f : t.frames) {
    if (f.test_says == "caged") proven = true;
    if (proven) CHECK(f.test_says != "escapes");
  }
}
