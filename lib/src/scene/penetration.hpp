// The exact test "does the object overlap a robot or obstacle at this orientation" (interiors
// overlap; touching is free). Plain rationals, no arrangements: it decides `invalid` on its own
// and checks the slice arrangements against an independent computation.
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck::detail {

/// Robots and obstacles whose interiors the object overlaps with its reference point at
/// `position` and orientation `rotation`. `body_triangles` tile the object in its body frame
/// (reference point at the origin); `obstacle_triangles[j]` tile obstacle j.
std::vector<Penetration> penetrations_at(const Scene& scene,
                                         const std::vector<Ring>& body_triangles,
                                         const std::vector<std::vector<Ring>>& obstacle_triangles,
                                         const ExactRotation& rotation, const Point2& position);

}  // namespace cagecheck::detail
