// A plan, in floating point, for leaving a contact at the start (issue 18, docs/theory.md
// "Contact at the start"): where the object touches a robot or an obstacle at its pose, the
// inner model covers the start (its robots are grown, its obstacles dilated) and a turn there
// needs clearance the object does not have, so no escape could ever be proven. A first
// translation away from the contacts gives the inner model a free start. Only a plan: the leg
// and the point it reaches are checked exactly by the verifier.
#pragma once

#include <cagecheck/geometry/vec2.hpp>
#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck::detail {

/// Unit directions for translating the object away from its start, best first: those that
/// increase its distance from every robot and obstacle within `near` of it (to first order,
/// by the contact normals), the one that does so most first; with no such contact, evenly
/// spread directions.
std::vector<Vec2> release_directions(const Scene& scene, double near);

}  // namespace cagecheck::detail
