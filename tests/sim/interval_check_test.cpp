// Trajectories proven between frames (sim/interval_check): hand-made trajectories of the ring of
// four robots around a square, whose robustness margin is 2 - 5/4 sqrt 2 = 0.2322 (docs/cli.md,
// margin): a drift below it is caged throughout, one above it is not proven, with the margin
// found below the drift; a frame that escapes loses its interval; without recorded drift, the
// distance between the frames' places is used.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/sim/interval_check.hpp>
#include <cagecheck/sim/trajectory_check.hpp>

#include <catch2/catch.hpp>

using namespace cagecheck;

namespace {

Scene ring(const Rational& distance) {
  Scene s = parse_scene(
      "object:\n  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]\n"
      "robots:\n  - {center: [1, 0], radius: 1}\n  - {center: [0, 1], radius: 1}\n"
      "  - {center: [-1, 0], radius: 1}\n  - {center: [0, -1], radius: 1}\n",
      "ring.yaml");
  s.robots[0].center = Point2{distance, Rational(0)};
  s.robots[1].center = Point2{Rational(0), distance};
  s.robots[2].center = Point2{-distance, Rational(0)};
  s.robots[3].center = Point2{Rational(0), -distance};
  return s;
}

SimFrame frame(const Scene& s, double time, std::vector<Rational> drift) {
  SimFrame f;
  f.time = time;
  f.step = static_cast<int>(time);
  f.scene = s;
  f.spinning.assign(s.robots.size(), false);
  f.drift = std::move(drift);
  return f;
}

VerifyOptions limits() {
  VerifyOptions o;
  o.max_arcs = 1024;
  o.time_limit = 1e6;  // the arc limit decides, not the machine's speed
  return o;
}

}  // namespace

TEST_CASE("an interval is caged throughout when frame k shrunk by the drift is caged",
          "[interval]") {
  Trajectory t;
  const Scene caged = ring(Rational(5, 2));
  const std::vector<Rational> small(4, Rational(1, 10)), large(4, Rational(3, 10));
  t.frames = {frame(caged, 0, {}), frame(caged, 1, small), frame(caged, 2, large),
              frame(ring(Rational(3)), 3, small), frame(caged, 4, small)};
  const VerifyOptions o = limits();
  std::vector<FrameVerdict> verdicts;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    FrameVerdict v;
    v.verdict = verify(t.frames[k].scene, o).verdict;
    if (k + 1 < t.frames.size()) v.interval = check_interval(t, k, v.verdict, o);
    verdicts.push_back(v);
  }
  REQUIRE(verdicts[3].verdict == Verdict::Escapes);  // gaps of 3 sqrt 2 - 2 > 2
  // 0-1: drift 1/10 < 0.2322.
  CHECK(verdicts[0].interval->verdict == IntervalVerdict::CagedThroughout);
  CHECK(verdicts[0].interval->drift == Rational(1, 10));
  // 1-2: drift 3/10 > 0.2322: not proven; three bisection steps on [0, 3/10] prove 9/40.
  CHECK(verdicts[1].interval->verdict == IntervalVerdict::NotProven);
  REQUIRE(verdicts[1].interval->margin_lower);
  CHECK(*verdicts[1].interval->margin_lower == Rational(9, 40));
  // 2-3 starts from a caged frame with drift 1/10: caged throughout; 3-4 starts from an escape.
  CHECK(verdicts[2].interval->verdict == IntervalVerdict::CagedThroughout);
  CHECK(verdicts[3].interval->verdict == IntervalVerdict::Lost);
  const TrajectoryCheck c = check_trajectory(t, verdicts);
  CHECK(c.continuous);
  CHECK(c.time_total == 4);
  CHECK(c.time_proven == 2);
  CHECK(c.intervals_not_proven == std::vector<std::size_t>{1, 3});
  CHECK(c.exit_code() == 1);  // frame 3 escapes
}

TEST_CASE("without recorded drift the frames' places give it, straight motion assumed",
          "[interval]") {
  Trajectory t;
  Scene moved = ring(Rational(5, 2));
  moved.robots[2].center = Point2{Rational(-5, 2) + Rational(3, 40), Rational(4, 40)};
  t.frames = {frame(ring(Rational(5, 2)), 0, {}), frame(moved, 1, {})};
  bool recorded = true;
  const Rational d = interval_drift(t, 0, recorded);
  CHECK_FALSE(recorded);
  CHECK(d >= Rational(1, 8));  // a (3, 4, 5) move of length 1/8
  CHECK(to_double(d) == Approx(0.125).epsilon(1e-9));
  const IntervalCheck c = check_interval(t, 0, Verdict::Caged, limits());
  CHECK(c.verdict == IntervalVerdict::CagedThroughout);
  CHECK_FALSE(c.drift_recorded);
}
