// The validator's exact rule for a turn that starts (or ends) with the object touching a robot
// (docs/theory.md, "The witness validator"). The general turn rule asks for clearance r + rho *
// dphi at a turn's end poses, which no turn out of a contact has; this one follows the robot's
// centre exactly. Internal to the validator.
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck::detail {

/// The object turning in place by the relative rotation `turn` (an exact rotation of angle phi,
/// |phi| < pi/2, counter-clockwise when phi > 0), from a pose at which the robot's centre lies at
/// `centre` in the object's body frame, never overlaps the robot (touching allowed): for every
/// angle t between 0 and phi, the centre turned back, R(-t) centre, stays at distance >= radius
/// from every triangle of `body`. With u = tan(t/2), rational at the end of the turn for an exact
/// rotation, each condition is a polynomial in u of degree at most four, certified nonnegative on
/// the turn by its Bernstein coefficients (all nonnegative). Sufficient, exact; false when it
/// cannot certify. Filters that never change the answer decide first where they can: a triangle
/// farther from the centre than the radius plus the chord the centre turns through is clear
/// (certified boxes), and each coefficient is enclosed in interval arithmetic, the rationals
/// deciding only an enclosure that straddles 0. `filtered` false: the rationals alone (tests).
bool turn_keeps_clear(const std::vector<Ring>& body, const Point2& centre, const Rational& radius,
                      const ExactRotation& turn, bool filtered = true);

}  // namespace cagecheck::detail
