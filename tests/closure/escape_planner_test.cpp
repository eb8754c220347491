// The sampling planner (escape_planner.hpp, docs/theory.md "Sampled escapes first"): its
// nearest-pose search against a scan of every pose, the floating-point clearance it plans with
// against hand-computed distances, its paths (from the start, beyond the escape radius, the
// margin kept along every motion, the same on every run), their witnesses against the exact
// validator, and verify's use of it: an escape found by it is validated, the same scene escapes
// without it, and a cage gives it no path.
#include "closure/escape_planner.hpp"
#include "closure/planned_witness.hpp"
#include "closure/pose_index.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "support/data_scene.hpp"

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::test::data_scene;

namespace {

double wrapped(double a) {
  return a - 2 * M_PI * std::round(a / (2 * M_PI));
}

// The escape radius as the validator has it for a scene without a threshold: M + rho.
double clutter_plus_rho(const FloatModel& m) {
  double clutter = 0;
  for (std::size_t i = 0; i < m.centres.size(); ++i)
    clutter = std::max(clutter, norm(m.centres[i]) + m.radii[i]);
  return clutter + m.rho;
}

Scene square_scene() {
  Scene s;
  s.object.outer = {{Rational(-1, 2), Rational(-1, 2)},
                    {Rational(1, 2), Rational(-1, 2)},
                    {Rational(1, 2), Rational(1, 2)},
                    {Rational(-1, 2), Rational(1, 2)}};
  s.reference = {0, 0};
  s.robots = {Robot{{3, 0}, 1}};
  return s;
}

}  // namespace

TEST_CASE("the pose index finds the pose a scan of every pose finds", "[planner]") {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> place(-5, 5), turn(-M_PI, std::nextafter(M_PI, 0.0));
  const double rho = 1.7;
  PoseIndex index(rho);
  std::vector<PlannedPose> poses;
  for (int i = 0; i < 3000; ++i) {
    // Some poses near the angle's seam at +-pi, where the metric goes the short way round.
    const double angle =
        i % 5 == 0 ? (i % 2 ? M_PI - 1e-3 * (i % 7) : -M_PI + 1e-3 * (i % 11)) : turn(random);
    poses.push_back({place(random), place(random), angle});
    index.add(poses.back().x, poses.back().y, angle);
    if (i % 97 != 0) continue;
    for (int k = 0; k < 20; ++k) {
      const PlannedPose q{place(random), place(random), k % 4 == 0 ? -M_PI + 1e-4 : turn(random)};
      double best = HUGE_VAL;
      for (const PlannedPose& p : poses) {
        const double d = std::hypot(p.x - q.x, p.y - q.y, rho * wrapped(p.theta - q.theta));
        best = std::min(best, d);
      }
      std::size_t compared = 0;
      const PlannedPose& found = poses[index.nearest(q.x, q.y, q.theta, compared)];
      CHECK(std::hypot(found.x - q.x, found.y - q.y, rho * wrapped(found.theta - q.theta)) ==
            Approx(best).epsilon(1e-12));
      CHECK(compared >= 1);
    }
  }
}

TEST_CASE("the planner's clearance against distances computed by hand", "[planner]") {
  Scene s = square_scene();
  const FloatModel m = float_model_of(s);
  // The robot of radius 1 at (3, 0), the square of half-side 1/2 about the reference point.
  CHECK(m.clearance_at({0, 0}, 0) == Approx(1.5));
  CHECK(m.clearance_at({1, 0}, 0) == Approx(0.5));
  CHECK(m.clearance_at({0, 0}, M_PI / 4) == Approx(2 - std::sqrt(0.5)));
  CHECK(m.clearance_at({2.5, 0}, 0) < 0);
  // Capped: a robot farther than the cap is not measured.
  CHECK(m.clearance_at({0, 0}, 0, 0.25) == 0.25);
  // A thin bar across the square, no vertex of either inside the other: an overlap.
  s.robots.clear();
  s.obstacles = {Obstacle{{{-2, Rational(-1, 10)},
                           {2, Rational(-1, 10)},
                           {2, Rational(1, 10)},
                           {-2, Rational(1, 10)}}}};
  CHECK(float_model_of(s).clearance_at({0, 0}, 0) < 0);
  CHECK(float_model_of(s).clearance_at({0, 1}, 0) == Approx(0.4));
}

TEST_CASE("the planner's path escapes, keeps its margin and validates", "[planner]") {
  const Scene scene = data_scene("paper/fig11-four-robots-searching.yaml");
  const FloatModel model = float_model_of(scene);
  const double margin = model.rho / 200;
  const double radius = clutter_plus_rho(model);
  EscapePlanner planner(model, radius, margin);
  const auto path = planner.grow(50000, {});
  REQUIRE(path);
  CHECK(planner.spent() <= 50000 + 2000);  // the motion under way when the budget ran out
  REQUIRE(path->size() >= 2);
  CHECK(path->front().x == 0);
  CHECK(path->front().y == 0);
  CHECK(path->front().theta == 0);
  CHECK(std::hypot(path->back().x, path->back().y) > radius);
  // Every motion keeps the margin at a dense sampling of it.
  for (std::size_t i = 1; i < path->size(); ++i) {
    const PlannedPose& a = (*path)[i - 1];
    const PlannedPose& b = (*path)[i];
    CHECK(std::fabs(b.theta - a.theta) <= M_PI + 1e-9);
    for (int k = 0; k <= 400; ++k) {
      const double t = k / 400.0;
      const PlannedPose p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                          a.theta + t * (b.theta - a.theta)};
      REQUIRE(planner.clearance(p) >= margin * (1 - 1e-9));
    }
  }
  // The same path on every run: its own random stream, a budget counted in work, not time.
  EscapePlanner again(model, radius, margin);
  const auto same = again.grow(50000, {});
  REQUIRE(same);
  REQUIRE(same->size() == path->size());
  for (std::size_t i = 0; i < path->size(); ++i) {
    CHECK((*same)[i].x == (*path)[i].x);
    CHECK((*same)[i].theta == (*path)[i].theta);
  }
  // As witness legs, accepted by the exact validator.
  const auto w = witness_from_plan(scene, planner, *path, 20000, {});
  REQUIRE(w);
  CHECK(w->poses.front().position.x == scene.reference.x);
  CHECK(w->poses.front().rotation.cos == 1);
  const WitnessCheck check = validate_witness(scene, *w, std::nullopt);
  INFO(check.problem);
  CHECK(check.valid);
  // Too few poses allowed: no witness rather than a cut-short one.
  CHECK_FALSE(witness_from_plan(scene, planner, *path, 3, {}));
}

TEST_CASE("the planner finds no way out of a cage", "[planner]") {
  const Scene scene = data_scene("paper/fig11-four-robots-closed.yaml");
  const FloatModel model = float_model_of(scene);
  EscapePlanner planner(model, clutter_plus_rho(model), model.rho / 200);
  CHECK_FALSE(planner.grow(30000, {}));
  CHECK(planner.spent() >= 30000);
  CHECK_FALSE(planner.grow(1000, {}, model.rho / 3200));  // nor with a smaller margin
}

TEST_CASE("verify: an escape the planner finds is validated, and found without it too",
          "[planner]") {
  // A star in robots that the first partitions do not decide: the planner finds its way out
  // before the arcs that would.
  const Scene scene = generate_scene("star", 1, 5);
  VerifyOptions with;
  with.time_limit = 120;
  const VerifyReport planned = verify(scene, with);
  REQUIRE(planned.verdict == Verdict::Escapes);
  CHECK(planned.reason.find("sampling planner") != std::string::npos);
  CHECK(planned.arcs == 0);
  REQUIRE(planned.witness);
  CHECK(validate_witness(scene, *planned.witness, scene.threshold).valid);
  VerifyOptions without = with;
  without.sampled_escapes = false;
  const VerifyReport proven = verify(scene, without);
  CHECK(proven.verdict == Verdict::Escapes);
  CHECK(proven.reason.find("sampling planner") == std::string::npos);
  CHECK(proven.arcs > 0);
}
