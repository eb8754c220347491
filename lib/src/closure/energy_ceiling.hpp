// The energy ceiling as a region of the reference point's plane (docs/theory.md, "Escape
// energy"): the half-plane above the ceiling, cut to a box far beyond the scene.
#pragma once

#include "closure/scene_frame.hpp"

#include <cagecheck/closure/verify_options.hpp>

#include <optional>

namespace cagecheck::detail {

/// The ceiling in the frame's coordinates: up . p <= level for p = origin + unit p_local.
Ceiling local_ceiling(const SceneFrame& frame, const Ceiling& world);

/// {p : up . p >= level} within a box about the reference point reaching four times past every
/// robot and obstacle and twice past the threshold: a convex counter-clockwise ring, or none when
/// the box lies wholly below the ceiling. Outside the box nothing is forbidden, which only adds
/// free space (the outer model stays a superset); an escape that goes there is measured by its
/// own highest pose.
std::optional<Ring> ceiling_region(const Scene& scene, const Ceiling& ceiling,
                                   const std::optional<Rational>& threshold);

}  // namespace cagecheck::detail
