// Where a scene lies, its unit and the range of its numbers (issue 18, docs/scene-format.md
// "Supported range", docs/theory.md "Position and unit"): verify answers the same, with the same
// number of arcs, wherever the scene is and whatever its unit; numbers outside the supported
// range are refused with their place in the file; scenes at the edges of the range are verified,
// sliced and tested without a crash.
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/slice/free_slice.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

#include <algorithm>

using namespace cagecheck;
using cagecheck::test::data_scene;

namespace {

Rational ten_to(int exponent) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(exponent)));
  return exponent >= 0 ? Rational(p) : Rational(mpz_class(1), p);
}

// The scene scaled by k about the origin, then moved by t (exact).
Scene transformed(Scene scene, const Rational& k, const Point2& t) {
  auto map = [&](Point2& p) { p = Point2{k * p.x + t.x, k * p.y + t.y}; };
  for (Point2& p : scene.object.outer) map(p);
  for (Ring& h : scene.object.holes) std::for_each(h.begin(), h.end(), map);
  map(scene.reference);
  scene.reference_given = true;
  for (Robot& r : scene.robots) {
    map(r.center);
    r.radius *= k;
  }
  for (Obstacle& o : scene.obstacles) std::for_each(o.vertices.begin(), o.vertices.end(), map);
  if (scene.threshold) *scene.threshold *= k;
  return scene;
}

VerifyReport run(const Scene& scene, VerifyMode mode = VerifyMode::Certified) {
  VerifyOptions options;
  options.mode = mode;
  options.slices = 72;
  options.time_limit = 120;
  return verify(scene, options);
}

std::string refusal(const std::string& text) {
  try {
    parse_scene(text, "range.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a cage shifted by 1e9 or scaled by 1e-9 is the same cage, in as many arcs",
          "[verify][range]") {
  const Scene scene = data_scene("paper/fig11-four-robots-closed.yaml");
  const VerifyReport base = run(scene);
  REQUIRE(base.verdict == Verdict::Caged);
  for (const auto& [k, t] : {std::pair<Rational, Point2>{1, {ten_to(9), -ten_to(9)}},
                             {ten_to(-9), {0, 0}},
                             {ten_to(9), {Rational(7, 3), 0}},
                             {Rational(3, 7) * ten_to(-9), {ten_to(12), ten_to(12)}}}) {
    INFO("scale " << to_string(k) << ", shift (" << to_string(t.x) << ", " << to_string(t.y)
                  << ")");
    const VerifyReport r = run(transformed(scene, k, t));
    CHECK(r.verdict == Verdict::Caged);
    CHECK(r.arcs == base.arcs);
    // The displacement bounds scale along, up to their rounding to doubles.
    CHECK(r.cage.value().max_displacement_upper ==
          Approx(to_double(k) * base.cage.value().max_displacement_upper).epsilon(1e-12));
    CHECK(r.cage.value().max_displacement_lower ==
          Approx(to_double(k) * base.cage.value().max_displacement_lower).epsilon(1e-12));
    CHECK(r.cage.value().full_turn == base.cage.value().full_turn);
  }
}

TEST_CASE("an escape moved to x = 1e17 still escapes, with a witness valid where it is",
          "[verify][range]") {
  for (const char* name :
       {"examples/square-two-robots.yaml", "examples/bar-must-rotate-to-escape.yaml",
        "regression/keyhole-plate.yaml"}) {
    INFO(name);
    const Scene base = data_scene(name);
    const Scene far = transformed(base, 1, Point2{ten_to(17), Rational(-1, 3)});
    const VerifyReport a = run(base);
    const VerifyReport b = run(far);
    REQUIRE(a.verdict == Verdict::Escapes);
    REQUIRE(b.verdict == Verdict::Escapes);
    CHECK(a.arcs == b.arcs);
    REQUIRE(b.witness);
    CHECK(validate_witness(far, *b.witness, far.threshold).valid);
    CHECK_FALSE(validate_witness(base, *b.witness, base.threshold).valid);  // it starts elsewhere
  }
}

TEST_CASE("a threshold beyond every robot and obstacle is reached by the witness",
          "[verify][range]") {
  // Thresholds past M + rho are infinity to the verifier; the witness is extended to pass them.
  const Scene scene = data_scene("examples/square-two-robots.yaml");
  for (const Rational& d : {Rational(1000), ten_to(25)}) {
    Scene s = scene;
    s.threshold = d;
    const VerifyReport r = run(s);
    REQUIRE(r.verdict == Verdict::Escapes);
    REQUIRE(r.threshold == d);
    CHECK(validate_witness(s, *r.witness, d).valid);
  }
  Scene caged = data_scene("paper/fig11-four-robots-closed.yaml");
  caged.threshold = ten_to(20);
  CHECK(run(caged).verdict == Verdict::Caged);
}

TEST_CASE("numbers outside the supported range are refused with their place", "[scene][range]") {
  const std::string head = "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\n";
  CHECK(refusal(head + "robots:\n  - {center: [1e31, 0], radius: 1}\n") ==
        "range.yaml:4:15: robots[0].center[0]: the number 1e+31 is outside the supported range: "
        "nonzero "
        "numbers must have a magnitude between 1e-30 and 1e30");
  CHECK(refusal(head + "robots:\n  - {center: [3, 0], radius: 1e-31}\n")
            .find("range.yaml:4:30: robots[0].radius: the number 1e-31") == 0);
  CHECK(refusal(head + "robots: []\nthreshold: 1e999\n")
            .find("range.yaml:4:12: threshold: the number") == 0);
  CHECK(refusal("object:\n  vertices: [[-1e-20, -1e-20], [1e-20, -1e-20], [1e-20, 1e-20], [-1e-20, "
                "1e-20]]\n"
                "robots:\n  - {center: [1e-7, 0], radius: 1e-9}\n")
            .find("range.yaml:4:5: robots[0]: the robot lies 1.01e+13 times the object's extent "
                  "from the reference "
                  "point; the supported range is 1e12 times it") == 0);
  CHECK(refusal(head + "robots:\n  - {center: [3, 0], radius: 1e-13}\n")
            .find("range.yaml:4:5: robots[0]: the radius is 1e-13") == 0);
  CHECK(refusal(head + "robots: []\nobstacles:\n  - vertices: [[2, 0], [3, 0], [2e13, 1]]\n")
            .find("range.yaml:5:32: obstacles[0].vertices[2]: the vertex lies 2e+13 times") == 0);
  // The edges themselves are inside.
  CHECK(refusal(head + "robots:\n  - {center: [999999999999, 0], radius: 1}\n  - {center: [3, 0], "
                       "radius: 1e-12}\n"
                       "threshold: 1e30\n") == "accepted");
  // A scene made in code is checked by verify itself.
  Scene s = parse_scene(head + "robots: []\n", "code.yaml");
  s.robots.push_back(Robot{Point2{ten_to(31), 0}, 1});
  const VerifyReport r = run(s);
  CHECK(r.verdict == Verdict::Invalid);
  CHECK(r.reason.find("outside the supported range: robots[0].center[0]") != std::string::npos);
}

TEST_CASE("scenes at the edges of the supported range are verified, sliced and tested",
          "[verify][range]") {
  const Scene cage = data_scene("paper/fig11-four-robots-closed.yaml");
  const Scene escape = data_scene("examples/bar-must-rotate-to-escape.yaml");
  std::vector<std::pair<std::string, Scene>> scenes{
      {"cage, largest numbers near 1e30", transformed(cage, ten_to(29) * 4, {0, 0})},
      {"cage, smallest numbers near 1e-30", transformed(cage, ten_to(-28) * 2, {0, 0})},
      {"cage of size 1 at 1e29", transformed(cage, 1, {ten_to(29), -ten_to(29)})},
      {"escape, largest numbers near 1e30", transformed(escape, ten_to(29), {0, 0})},
      {"escape of size 1e-18 at 1e-6", transformed(escape, ten_to(-18), {ten_to(-6), 0})}};
  // Robots at the relative edges: one 1e12 extents away, one 1e-12 extents small, beside a cage.
  Scene edges = cage;
  edges.robots.push_back(
      Robot{Point2{ten_to(12) * Rational(99, 100), 0}, 1});  // the star's extent is 0.995
  edges.robots.push_back(Robot{Point2{5, 5}, ten_to(-12)});
  scenes.push_back({"cage with a robot 1e12 extents away and one of 1e-12 extents", edges});
  for (const auto& [what, scene] : scenes) {
    INFO(what);
    const Scene read_back =
        parse_scene(scene_to_yaml(scene), "edge.yaml");  // the reader accepts it
    const VerifyReport certified = run(read_back);
    CHECK(certified.reason.find("internal error") == std::string::npos);
    CHECK(certified.verdict == (what.rfind("cage", 0) == 0 ? Verdict::Caged : Verdict::Escapes));
    const VerifyReport sampled = run(read_back, VerifyMode::Sampled);
    CHECK(sampled.verdict != Verdict::Invalid);
    const SliceReport slice = compute_slice_near(read_back, 0.3, 1e-6, SliceOptions{16, 64});
    CHECK(slice.penetrations.empty());
    const DecentralReport team = decentralized_test(read_back);
    CHECK(team.robots.size() == read_back.robots.size());
  }
}
