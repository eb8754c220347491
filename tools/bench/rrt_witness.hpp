// RRT-Connect's escape paths as exact escape witnesses (issue 18): an independent search whose
// findings the witness validator can check, so that a `caged` from verify can be held against
// an escape found another way (tests/rrt_witness_test.cpp).
#pragma once

#include "rrt_baseline.hpp"

#include <cagecheck/witness/witness_validator.hpp>

#include <optional>

namespace cagecheck::bench {

/// The path as witness legs the validator understands: each planned motion cut into steps that
/// move the reference point at most `max_step` and turn at most `max_turn` radians, each step a
/// turn in place (split halfway) followed by a translation. Positions are the planned doubles,
/// held exactly; rotations are exact, within 1e-9 rad of the planned angles. The first pose is
/// the file's pose. Nothing is checked here.
EscapeWitness witness_from_path(const Scene& scene, const std::vector<PlannedPose>& path,
                                double max_step, double max_turn);

/// RRT-Connect (budget in seconds, OMPL seed) planning with every robot and obstacle kept at
/// `clearance` from the object, its path turned into a witness with steps small against the
/// clearance, and that witness validated exactly against the scene and its threshold. Empty when
/// no path was found within the budget or its witness fails validation.
std::optional<EscapeWitness> rrt_escape_witness(const Scene& scene, double clearance, double budget,
                                                std::uint32_t seed);

}  // namespace cagecheck::bench
