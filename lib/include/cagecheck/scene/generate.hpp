// Seeded, reproducible scene families for the cross-check and property tests (docs/generator.md).
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cagecheck {

/// The families: `ring` (convex object, equal robots), `star` (star-shaped object), `nonconvex`
/// (L, C and comb shapes), `holed` (objects with a hole, sometimes a robot inside it), `mixed`
/// (mixed radii), `obstacles` (fewer robots and walls), `thin` (thin obstacles: a plate with a
/// cavity and channel around a fixed bar, a plate with a hole around a fixed peg and a threshold,
/// or a convex object among few robots and thin bars).
const std::vector<std::string>& generator_families();

/// Scene number `index` of `family` for `seed`: the same arguments give the same scene on every
/// run and machine (own random stream, no library distributions). Robots stand in a jittered
/// ring whose gaps are drawn around the object's width, so many scenes are near-critical; the
/// object never penetrates a robot or obstacle at its pose. Throws std::invalid_argument for an
/// unknown family.
Scene generate_scene(const std::string& family, std::uint64_t seed, std::uint64_t index);

/// The decisiveness scene of issue 3: a regular hexagon of circumradius 1 (width sqrt 3) at the
/// origin inside n equally spaced robots of radius 1/2, the gap between neighbours `gap_ratio`
/// times the width (the ring never closer than 1.51, so the hexagon turns freely). Caged below 1,
/// escapes above. Coordinates rounded to 6 decimals.
Scene hexagon_ring_scene(int robots, double gap_ratio);

/// The scene as YAML in format v1, numbers written exactly (decimals when finite, else "p/q"), so
/// that reading it back gives the same scene.
std::string scene_to_yaml(const Scene& scene);

}  // namespace cagecheck
