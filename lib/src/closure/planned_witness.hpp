// A sampling planner's path as escape witness legs (docs/theory.md, "Sampled escapes first"):
// along each planned motion, steps sized by the clearance at their start, each a turn in place
// then a translation. Nothing is checked here: the validator decides.
#pragma once

#include "closure/escape_planner.hpp"

#include <cagecheck/witness/witness_validator.hpp>

#include <optional>

namespace cagecheck::detail {

/// The label of a witness pose at `rotation` planned at angle `theta`: the rotation's own angle
/// estimate, moved by whole turns to lie nearest `theta` (so that labels unwrap along the plan).
double label_near(const ExactRotation& rotation, double theta);

/// Each step's turn moves every point of the object at most 0.4 of the (floating-point)
/// clearance at its start, so that it keeps the validator's turn rule (rho times half the turn
/// within the clearance at both ends), and the step is short enough for its translation to stay
/// clear of what the planned motion kept clear of (planned_witness.cpp). Positions are the
/// planned doubles added exactly to the reference point; rotations exact, within a thousandth of
/// the margin over rho of the planned angles. Empty when the path would need more than
/// `max_poses` poses or passes a pose without clearance.
std::optional<EscapeWitness> witness_from_plan(const Scene& scene, const EscapePlanner& planner,
                                               const std::vector<PlannedPose>& path,
                                               std::size_t max_poses, const Deadline& deadline);

}  // namespace cagecheck::detail
