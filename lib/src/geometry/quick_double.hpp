// A cheap double approximation of a rational for floating-point filters (docs/theory.md,
// "Exactness": the filter only finds the exact sign sooner; where its bound does not decide,
// rationals do). mpq_get_d divides the numerator by the denominator in multiple precision, which
// dominated the profiles of small escapes (issue 7); converting both parts first and dividing in
// double costs a fraction of that.
#pragma once

#include <cagecheck/geometry/rational.hpp>

#include <cmath>

namespace cagecheck::detail {

/// An approximation of `value` with relative error below 3 * 2^-52 (mpz_get_d truncates each
/// part: below 2^-52 each; the division rounds: 2^-53), or absolute error below 2^-1074 where the
/// quotient is subnormal. Parts too large for a double fall back to mpq_get_d (error below
/// 2^-52 relative).
inline double quick_double(const Rational& value) {
  const double num = mpz_get_d(value.get_num_mpz_t());
  const double den = mpz_get_d(value.get_den_mpz_t());
  if (!std::isfinite(num) || !std::isfinite(den)) return value.get_d();
  return num / den;
}

}  // namespace cagecheck::detail
