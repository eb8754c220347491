// The trajectory file (docs/simulation.md) that `simulate` writes and `verify-trajectory` reads.
#pragma once

#include <cagecheck/sim/simulate.hpp>

#include <string>

namespace cagecheck {

/// The trajectory file (docs/simulation.md): a YAML stream, a header document, then one document
/// per frame holding the frame's scene in the scene format.
std::string trajectory_to_yaml(const Trajectory& trajectory);

/// Reads a trajectory file; throws SceneError naming file, line, column and element.
Trajectory load_trajectory_file(const std::string& path);

}  // namespace cagecheck
