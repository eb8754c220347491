// Closed intervals with rational ends that hold an irrational quantity (docs/theory.md, "Curved
// outlines": an elliptical arc's centre and axes are known only within such intervals). Every
// operation rounds outward, so a true value inside its operands' intervals stays inside the result.
#pragma once

#include <cagecheck/geometry/rational.hpp>

namespace cagecheck::detail {

struct RationalInterval {
  Rational lo;
  Rational hi;

  static RationalInterval exactly(const Rational& v) { return {v, v}; }
  bool is_exact() const { return lo == hi; }
  bool certainly_positive() const { return lo > 0; }
  bool certainly_negative() const { return hi < 0; }
  Rational midpoint() const { return (lo + hi) / 2; }
};

RationalInterval operator+(const RationalInterval& a, const RationalInterval& b);
RationalInterval operator-(const RationalInterval& a, const RationalInterval& b);
RationalInterval operator-(const RationalInterval& a);
RationalInterval operator*(const RationalInterval& a, const RationalInterval& b);
/// Precondition: b excludes 0 (certainly positive or certainly negative).
RationalInterval operator/(const RationalInterval& a, const RationalInterval& b);
RationalInterval square(const RationalInterval& a);

/// The interval widened to ends of `bits` significant bits (dyadic rationals): keeps numerators
/// and denominators short through long chains of operations. An exact value stays exact.
RationalInterval rounded_out(const RationalInterval& a, long bits);

/// The square root, each end rounded outward at `bits` bits. A negative lower end counts as 0
/// (the caller knows the true value is not negative).
RationalInterval sqrt_of(const RationalInterval& a, long bits);

/// cos and sin of an angle in degrees, at `bits` bits; exact at multiples of 90 degrees.
/// Empty when the precision cannot tell on which side of an extremum of the function the angle
/// lies (a larger `bits` will).
std::optional<RationalInterval> cos_degrees(const Rational& degrees, long bits);
std::optional<RationalInterval> sin_degrees(const Rational& degrees, long bits);

}  // namespace cagecheck::detail
