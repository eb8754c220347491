// The report of `verify-trajectory` for people (text) and programs (JSON) (docs/simulation.md),
// and a frame's verdict as one JSON line (what a worker process hands back).
#pragma once

#include <cagecheck/sim/trajectory_check.hpp>

#include <string>

namespace cagecheck {

/// Frame k's verdict as one JSON line (keys frame, verdict, seconds, arcs, reason, escape).
std::string frame_verdict_json(std::size_t frame, const FrameVerdict& verdict);
/// Reads a line of frame_verdict_json. Throws std::runtime_error when it is not one.
FrameVerdict frame_verdict_from_json(const std::string& line);

/// The whole report; `path` names the trajectory file.
std::string trajectory_check_json(const std::string& path, const Trajectory& trajectory,
                                  const std::vector<FrameVerdict>& verdicts,
                                  const TrajectoryCheck& check);
std::string trajectory_check_text(const std::string& path, const Trajectory& trajectory,
                                  const std::vector<FrameVerdict>& verdicts,
                                  const TrajectoryCheck& check);

}  // namespace cagecheck
