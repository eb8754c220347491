// Object closure over every orientation: `cagecheck verify` (docs/theory.md, "What the answers
// mean" and "Over every orientation").
#pragma once

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/closure/verify_options.hpp>
#include <cagecheck/scene/scene.hpp>

#include <string>
#include <vector>

namespace cagecheck {

/// Why `verify` would answer `invalid` for a scene that reads well: outside the supported range,
/// or the object overlapping robots or obstacles at its pose (one line each); empty when
/// nothing. `cagecheck check` reports these too.
std::vector<std::string> invalid_scene_problems(const Scene& scene);

/// One of those problems: the element at fault ("robots[2]", "obstacles[0]"; empty for the scene
/// as a whole) and what is wrong with it, so that a reader of the file can say where it stands.
struct ElementProblem {
  std::string element;
  std::string message;
};
std::vector<ElementProblem> invalid_scene_elements(const Scene& scene);

/// Decides object closure for the scene. Never throws for a valid scene except on internal
/// errors (std::logic_error).
VerifyReport verify(const Scene& scene, const VerifyOptions& options = {});

/// The threshold verify uses for `scene` with `options`: the options' (VerifyOptions::threshold,
/// where set), else the scene's; empty for infinity.
std::optional<Rational> threshold_in_force(const Scene& scene, const VerifyOptions& options);

}  // namespace cagecheck
