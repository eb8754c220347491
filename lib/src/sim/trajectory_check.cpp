// Frames of a trajectory classified by their exact verdicts (docs/simulation.md).
#include <cagecheck/sim/trajectory_check.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace cagecheck {
namespace {

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

bool controller_closed(SimPhase phase) {
  return phase == SimPhase::Closed || phase == SimPhase::Transport || phase == SimPhase::Arrived;
}

// The time each interval covers, proven or not, from the intervals' verdicts (continuous only).
void add_intervals(TrajectoryCheck& c, const Trajectory& t,
                   const std::vector<FrameVerdict>& verdicts) {
  const std::size_t n = verdicts.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (!verdicts[k].interval) continue;
    c.continuous = true;
    const double span = t.frames[k + 1].time - t.frames[k].time;
    c.time_total += span;
    const bool after = c.first_caged && k >= *c.first_caged;
    if (after) c.time_after_first += span;
    if (verdicts[k].interval->verdict == IntervalVerdict::CagedThroughout) {
      c.time_proven += span;
    } else if (after) {
      c.intervals_not_proven.push_back(k);
    }
  }
}

}  // namespace

FrameVerdict frame_verdict(const SimFrame& frame, const VerifyReport& report) {
  FrameVerdict v{report.verdict, report.seconds, report.arcs, report.reason, "", std::nullopt};
  if (report.witness) {
    // How the object gets out, in a few words: the farthest the reference point goes, turns.
    const Point2& start = frame.scene.reference;
    double farthest = 0, turn = 0;
    for (const WitnessPose& p : report.witness->poses) {
      farthest = std::max(farthest, std::hypot(to_double(p.position.x - start.x),
                                               to_double(p.position.y - start.y)));
      turn = std::max(turn, std::abs(p.theta));
    }
    v.escape = std::to_string(report.witness->poses.size() - 1) + " legs, turning up to " +
               fixed(turn * 180 / M_PI, 1) + " deg, out to " + fixed(farthest, 3) +
               " from the start";
  }
  return v;
}

std::optional<std::size_t> first_said_closed(const Trajectory& t) {
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const std::string& says = t.frames[k].test_says;
    if (says == "closed" || says == verdict_name(Verdict::Caged) ||
        says == verdict_name(Verdict::Immobilized))
      return k;
  }
  return std::nullopt;
}

std::optional<std::size_t> first_acted_closed(const Trajectory& t) {
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const SimPhase phase = t.frames[k].phase;
    if (phase != SimPhase::Approach && phase != SimPhase::Search) return k;
  }
  return std::nullopt;
}

TrajectoryCheck check_trajectory(const Trajectory& trajectory,
                                 const std::vector<FrameVerdict>& verdicts) {
  if (verdicts.size() != trajectory.frames.size()) {
    throw std::invalid_argument("check_trajectory: one verdict per frame");
  }
  // After the first proven cage, a frame that escapes has lost closure (proven); one that is
  // undecided has not been shown to keep it (unproven).
  TrajectoryCheck c;
  for (std::size_t k = 0; k < verdicts.size(); ++k) {
    const Verdict v = verdicts[k].verdict;
    const bool proven = proves_closure(v);
    if (proven && !c.first_caged) c.first_caged = k;
    if (!proven && c.first_caged)
      (v == Verdict::Escapes || v == Verdict::Invalid ? c.lost : c.unproven).push_back(k);
    if (!proven && controller_closed(trajectory.frames[k].phase)) c.claimed_not_proven.push_back(k);
  }
  add_intervals(c, trajectory, verdicts);
  return c;
}

}  // namespace cagecheck
