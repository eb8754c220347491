// The part of a convex body that stays covered while it turns through an arc, and a convex set
// that holds all of it meanwhile (docs/theory.md, "Rotation cores"): what the outer (inner)
// model of an arc may use for the object with robots at full size, in place of shrinking
// (growing) every robot by epsilon = rho delta.
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <optional>

namespace cagecheck::detail {

/// The largest spread a rotation core is built for: below it the middle constraint's argument
/// holds (docs/theory.md, "Rotation cores"), with room to spare.
constexpr double kMaxCoreSpread = 0.7;

/// A convex counter-clockwise ring inside the intersection of R_phi K over every phi in
/// [-alpha, alpha], alpha the angle of `spread` (at least spread.angle_lower): K turned either way
/// by `spread`, and each edge line n . x <= h with h > 0 moved in to n . x <= h cos(spread).
/// `body` is convex, counter-clockwise, its corners rational, in any frame whose origin is the
/// centre of rotation. Empty when nothing is left, or when spread.angle_upper exceeds
/// kMaxCoreSpread.
std::optional<Ring> rotation_core(const Ring& body, const ExactRotation& spread);

/// A convex counter-clockwise ring containing the union of R_phi K over every phi in
/// [-alpha, alpha]: the hull of each corner v turned either way by `spread` and of v / cos(spread)
/// (where the tangents to v's arc at its two ends meet). Empty when spread.angle_upper exceeds
/// kMaxCoreSpread.
std::optional<Ring> swept_hull(const Ring& body, const ExactRotation& spread);

}  // namespace cagecheck::detail
