// An earlier escape's path followed again in a scene that differs from the one it was found in
// (docs/theory.md, "Earlier escapes"): the same planned poses, the steps between them sized by
// this scene's clearances, as the sampling planner's paths are (planned_witness.hpp). Only a
// proposal: the validator decides.
#pragma once

#include "slice/deadline.hpp"

#include <cagecheck/witness/witness_validator.hpp>

#include <optional>

namespace cagecheck::detail {

/// `earlier` (a witness of a scene with the same object, pose and reference point) as witness
/// legs sized by `scene`'s floating-point clearances, when every pose of it keeps clear of
/// `scene`'s robots and obstacles and the steps stay within a few thousand poses; the result is
/// not validated here. A pose of `earlier` without clearance in `scene` ends it: nothing.
std::optional<EscapeWitness> retraced_escape(const Scene& scene, const EscapeWitness& earlier,
                                             const Deadline& deadline);

/// `earlier` as it is when `validator` (of `scene`) passes it, else retraced_escape's path for
/// `scene` when the validator passes that: an escape of `scene`, decided by the validator alone
/// (docs/theory.md, "Earlier escapes"). Empty when neither passes or the deadline ends the push.
std::optional<EscapeWitness> followed_escape(const Scene& scene, const WitnessValidator& validator,
                                             const EscapeWitness& earlier,
                                             const Deadline& deadline);

}  // namespace cagecheck::detail
