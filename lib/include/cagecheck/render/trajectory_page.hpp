// `verify-trajectory --report FILE.html` (docs/simulation.md, "Between frames"): one
// self-contained HTML page of a verified trajectory.
#pragma once

#include <cagecheck/sim/trajectory_check.hpp>

#include <string>
#include <vector>

namespace cagecheck {

/// The page: where closure is first proven and lost, the share of time proven between frames
/// (with `--continuous`), the strip of frames and intervals over time, the intervals not proven
/// with their drift and proven margin, and the world at the first proven and at the last frame.
std::string trajectory_report_html(const std::string& label, const Trajectory& trajectory,
                                   const std::vector<FrameVerdict>& verdicts,
                                   const TrajectoryCheck& check);

}  // namespace cagecheck
