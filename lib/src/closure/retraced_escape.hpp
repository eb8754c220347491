// An earlier escape's path followed again in a scene that differs from the one it was found in
// (docs/theory.md, "Earlier escapes"): the same planned poses, the steps between them sized by
// this scene's clearances, as the sampling planner's paths are (planned_witness.hpp). Only a
// proposal: the validator decides.
#pragma once

#include "slice/deadline.hpp"

#include <cagecheck/closure/verify_options.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <optional>

namespace cagecheck::detail {

/// `earlier` (a witness of a scene with the same object, pose and reference point) as witness
/// legs sized by `scene`'s floating-point clearances, when every pose of it keeps clear of
/// `scene`'s robots and obstacles and the steps stay within a few thousand poses; the result is
/// not validated here. A pose of `earlier` without clearance in `scene` ends it: nothing.
/// Under a `ceiling`, every pose of the path is kept at or below it as it is pushed.
std::optional<EscapeWitness> retraced_escape(const Scene& scene, const EscapeWitness& earlier,
                                             const Deadline& deadline,
                                             const std::optional<Ceiling>& ceiling = std::nullopt);

/// `witness` with every pose whose reference point lies above the ceiling moved straight down
/// onto it (exact): the same legs, none of them above it (a translation leg joins two poses at
/// or below it, a turn keeps its place).
EscapeWitness held_under(EscapeWitness witness, const Ceiling& ceiling);

/// `earlier` as it is when `validator` (of `scene`) passes it, else, with `follow`,
/// retraced_escape's path for `scene` when the validator passes that: an escape of `scene`,
/// decided by the validator alone (docs/theory.md, "Earlier escapes"). Under a `ceiling` each is
/// held under it first (the validator knows no ceiling; held_under keeps every pose at or below
/// it). Empty when none passes or the deadline ends the push.
std::optional<EscapeWitness> followed_escape(const Scene& scene, const WitnessValidator& validator,
                                             const EscapeWitness& earlier, bool follow,
                                             const std::optional<Ceiling>& ceiling,
                                             const Deadline& deadline);

}  // namespace cagecheck::detail
