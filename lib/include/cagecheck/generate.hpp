// Seeded, reproducible scene families for the cross-check and property tests (docs/generator.md).
#pragma once

#include <cagecheck/scene.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cagecheck {

/// The families: `ring` (convex object, equal robots), `star` (star-shaped object), `nonconvex`
/// (L, C and comb shapes), `holed` (objects with a hole, sometimes a robot inside it), `mixed`
/// (mixed radii), `obstacles` (fewer robots and walls).
const std::vector<std::string>& generator_families();

/// Scene number `index` of `family` for `seed`: the same arguments give the same scene on every
/// run and machine (own random stream, no library distributions). Robots stand in a jittered
/// ring whose gaps are drawn around the object's width, so many scenes are near-critical; the
/// object never penetrates a robot or obstacle at its pose. Throws std::invalid_argument for an
/// unknown family.
Scene generate_scene(const std::string& family, std::uint64_t seed, std::uint64_t index);

/// The scene as YAML in format v1, numbers written exactly (decimals when finite, else "p/q"), so
/// that reading it back gives the same scene.
std::string scene_to_yaml(const Scene& scene);

}  // namespace cagecheck
