// Trajectories proven between frames (docs/simulation.md, "Between frames"; the proof in
// docs/theory.md, "How good is a cage: the robustness margin"): over the interval from frame k to
// frame k + 1 every robot stays within the drift Delta_k of its frame-k place, so frame k's scene
// with every radius reduced by Delta_k, proven caged, keeps the object caged throughout the
// interval, whatever it does.
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/sim/simulate.hpp>

#include <optional>

namespace cagecheck {

enum class IntervalVerdict {
  CagedThroughout,  ///< frame k shrunk by the drift is proven caged (or immobilized)
  NotProven,        ///< neither that nor an escape at frame k
  Lost              ///< frame k itself escapes (proven) or is invalid
};

/// "caged throughout", "not proven", "lost".
const char* interval_verdict_name(IntervalVerdict verdict);
std::optional<IntervalVerdict> interval_verdict_from_name(const std::string& name);

/// What is proven over the interval from frame k to frame k + 1.
struct IntervalCheck {
  IntervalVerdict verdict = IntervalVerdict::NotProven;
  /// Delta_k: the farthest any robot got from its frame-k place (frame k + 1's recorded drift),
  /// or, for a file without it, the distance between the frames' places (straight motion).
  Rational drift{0};
  bool drift_recorded = true;
  Verdict shrunk = Verdict::Undecided;  ///< verify on frame k shrunk by the drift
  /// Not proven, frame k proven caged: the largest shrink below the drift that a short bisection
  /// proved caged (0: only the frame itself). Empty otherwise.
  std::optional<Rational> margin_lower;
  double seconds = 0.0;
};

/// Delta_k for the interval from frame k to k + 1 (k + 1 < frames); `recorded` says whether the
/// file held it.
Rational interval_drift(const Trajectory& trajectory, std::size_t k, bool& recorded);

/// The interval from frame k to k + 1, given frame k's own verdict; `steps`: bisection steps of
/// the margin reported for an interval not proven.
IntervalCheck check_interval(const Trajectory& trajectory, std::size_t k, Verdict frame_verdict,
                             const VerifyOptions& options, int steps = 3);

}  // namespace cagecheck
