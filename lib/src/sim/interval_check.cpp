// Intervals between frames proven caged by shrunk scenes (docs/simulation.md, "Between frames").
#include <cagecheck/sim/interval_check.hpp>

#include "geometry/exact_bounds.hpp"

#include <cagecheck/closure/incremental_verifier.hpp>
#include <cagecheck/quality/robustness_margin.hpp>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace cagecheck {

const char* interval_verdict_name(IntervalVerdict v) {
  switch (v) {
    case IntervalVerdict::CagedThroughout:
      return "caged throughout";
    case IntervalVerdict::NotProven:
      return "not proven";
    case IntervalVerdict::Lost:
      return "lost";
  }
  return "not proven";
}

std::optional<IntervalVerdict> interval_verdict_from_name(const std::string& name) {
  for (IntervalVerdict v :
       {IntervalVerdict::CagedThroughout, IntervalVerdict::NotProven, IntervalVerdict::Lost}) {
    if (name == interval_verdict_name(v)) return v;
  }
  return std::nullopt;
}

Rational interval_drift(const Trajectory& t, std::size_t k, bool& recorded) {
  if (k + 1 >= t.frames.size()) throw std::invalid_argument("interval_drift: no frame after k");
  const SimFrame& next = t.frames[k + 1];
  const std::vector<Robot>& here = t.frames[k].scene.robots;
  recorded = !next.drift.empty();
  if (recorded) return *std::max_element(next.drift.begin(), next.drift.end());
  // Straight motion between the two places: the farthest point of a segment from its start is
  // its end.
  if (next.scene.robots.size() != here.size())
    throw std::invalid_argument("interval_drift: frames with different robots");
  Rational largest = 0;
  for (std::size_t i = 0; i < here.size(); ++i) {
    const Rational dx = next.scene.robots[i].center.x - here[i].center.x;
    const Rational dy = next.scene.robots[i].center.y - here[i].center.y;
    largest = std::max(largest, Rational(dx * dx + dy * dy));
  }
  return detail::sqrt_upper(largest);
}

IntervalCheck check_interval(const Trajectory& t, std::size_t k, Verdict frame_verdict,
                             const VerifyOptions& options, int steps) {
  const auto started = std::chrono::steady_clock::now();
  IntervalCheck c;
  c.drift = interval_drift(t, k, c.drift_recorded);
  const Scene& scene = t.frames[k].scene;
  const auto done = [&] {
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return c;
  };
  if (frame_verdict == Verdict::Escapes || frame_verdict == Verdict::Invalid) {
    c.verdict = IntervalVerdict::Lost;
    return done();
  }
  // The probes differ in their robots' radii only: each starts from the last cage's arcs.
  IncrementalVerifier verifier(options);
  c.shrunk = c.drift == 0 ? frame_verdict : verifier.verify(shrunk_robots(scene, c.drift)).verdict;
  if (proves_closure(c.shrunk)) {
    c.verdict = IntervalVerdict::CagedThroughout;
    return done();
  }
  if (!proves_closure(frame_verdict)) return done();
  // How far short it falls: the largest shrink below the drift that stays proven.
  Rational lo = 0, hi = c.drift;
  for (int step = 0; step < steps; ++step) {
    const Rational mid = (lo + hi) / 2;
    (proves_closure(verifier.verify(shrunk_robots(scene, mid)).verdict) ? lo : hi) = mid;
  }
  c.margin_lower = lo;
  return done();
}

}  // namespace cagecheck
