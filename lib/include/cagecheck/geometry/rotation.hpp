// Exact rational rotations with rigorously bounded angles (docs/theory.md, "Exactness").
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rational.hpp>

namespace cagecheck {

/// A rotation by a rational unit vector: cos^2 + sin^2 = 1 holds exactly. Its angle is irrational
/// in general and known only within [angle_lower, angle_upper] (radians, rounded outward).
struct ExactRotation {
  Rational cos{1};
  Rational sin{0};
  double angle_lower = 0.0;
  double angle_upper = 0.0;

  /// R * v, exact.
  Point2 apply(const Point2& v) const;
  /// The rotation back, R^-1 (exact; its angle bounds negated).
  ExactRotation inverse() const { return ExactRotation{cos, -sin, -angle_upper, -angle_lower}; }
  /// Midpoint of the angle bounds (for display only).
  double angle_estimate() const { return 0.5 * (angle_lower + angle_upper); }
};

/// The identity (exact, angle exactly 0).
ExactRotation identity_rotation();

/// The exact rotation with the smallest denominator whose angle lies within `tolerance` radians
/// of `radians`, proven with outward-rounded MPFR arithmetic. Built from a Pythagorean triple:
/// with t = p/q close to tan(phi/2), cos = (q^2 - p^2)/(p^2 + q^2), sin = 2pq/(p^2 + q^2),
/// composed with an exact quarter turn. `tolerance` must be in [1e-15, 0.1].
ExactRotation rotation_near(double radians, double tolerance);

/// Largest distance, rigorous and rounded up, between the angle of `rotation` and `radians`.
double angle_error_bound(const ExactRotation& rotation, double radians);

}  // namespace cagecheck
