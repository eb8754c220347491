// A trajectory verified frame by frame (docs/simulation.md, "Verifying a trajectory"): where
// closure is first proven, and after it every frame that loses it (proven escape) or where it is
// not proven, beside what the controllers' own closure test said.
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/sim/interval_check.hpp>
#include <cagecheck/sim/simulate.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// verify's answer for one frame, in the few words a trajectory report keeps of it.
struct FrameVerdict {
  Verdict verdict = Verdict::Undecided;
  double seconds = 0;
  std::size_t arcs = 0;
  std::string reason;  ///< verify's reason, when it gave one
  /// For an escape: how the object gets out (legs, the largest turn, how far out the path goes).
  std::string escape;
  /// `--continuous`, every frame but the last: the interval from it to the next frame.
  std::optional<IntervalCheck> interval;
};

/// The frame's verdict from verify's report on the frame's scene.
FrameVerdict frame_verdict(const SimFrame& frame, const VerifyReport& report);

/// The trajectory's frames classified.
struct TrajectoryCheck {
  std::optional<std::size_t> first_caged;  ///< first frame proven caged (or immobilized)
  std::vector<std::size_t> lost;           ///< after it: escapes or invalid (proven)
  std::vector<std::size_t> unproven;       ///< after it: undecided
  /// Frames where the controllers acted as if closed (phase closed, transport or arrived) that
  /// verify did not prove caged.
  std::vector<std::size_t> claimed_not_proven;

  /// `--continuous`: intervals checked, and after the first proven frame, the intervals (by
  /// their first frame) not proven caged throughout.
  bool continuous = false;
  std::vector<std::size_t> intervals_not_proven;
  /// `--continuous`: time covered by intervals caged throughout, the trajectory's time (first
  /// frame to last) and its time from the first proven frame on.
  double time_proven = 0, time_total = 0, time_after_first = 0;

  /// Closure proven and held at every later frame (and, continuous, every later interval).
  bool holds() const {
    return first_caged && lost.empty() && unproven.empty() && intervals_not_proven.empty();
  }
  /// verify-trajectory's exit code: 1 lost, 3 never proven or not proven at some frame (or
  /// interval), else 0.
  int exit_code() const { return !lost.empty() ? 1 : holds() ? 0 : 3; }
};

/// `verdicts[k]` is frame k's. Throws std::invalid_argument when the sizes differ.
TrajectoryCheck check_trajectory(const Trajectory& trajectory,
                                 const std::vector<FrameVerdict>& verdicts);

/// The first frame whose closure test said closed (the frames record what the controllers'
/// test said: "closed", or caged or immobilized for the exact test).
std::optional<std::size_t> first_said_closed(const Trajectory& trajectory);
/// The first frame at which the controllers acted on closure (phase past approach and search):
/// the paper's step (a) runs to its end first, so this may come later than first_said_closed.
std::optional<std::size_t> first_acted_closed(const Trajectory& trajectory);

}  // namespace cagecheck
