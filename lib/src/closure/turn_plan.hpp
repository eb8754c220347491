// A plan, in floating point, for the simplest escapes that need a turn: the object turns in place
// at its start to one orientation and slides out between two robots from there. Only a plan: the
// verifier builds the exact slice at that orientation and the witness, and the independent
// validator decides (docs/theory.md, "Over every orientation"). Doubles never decide a verdict
// here.
#pragma once

#include "slice/deadline.hpp"

#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck::detail {

struct TurnPlan {
  /// Angles (radians, signed: the direction of the turn) from 0 to the target, each step small
  /// enough for the validator's turn test with the clearance found at both ends (with margin).
  std::vector<double> angles;
};

/// Plans for up to `max_plans` target orientations sampled every 0.1 degree, then up to
/// `max_plans` more at which an edge of the object is normal to a chord (where it is narrowest
/// along it), each list most promising first: orientations the object reaches by turning in
/// place at which some pair of angularly neighbouring robots leaves a gap wider than the
/// object's extent along their chord (a straight passage between them may exist). Empty when no
/// such orientation is reached.
/// `deadline` is checked as the turns are explored.
std::vector<TurnPlan> plan_turns(const Scene& scene, int max_plans, const Deadline& deadline = {});

}  // namespace cagecheck::detail
