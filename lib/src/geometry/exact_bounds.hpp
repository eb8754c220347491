// Rational bounds of irrational quantities (docs/theory.md, "Exactness": doubles never decide).
#pragma once

#include <cagecheck/geometry/rational.hpp>

namespace cagecheck::detail {

/// A rational u >= sqrt(x), within a relative 2^-49 of it, with a power-of-two denominator and
/// at most 53 significant bits. Exact integer arithmetic: any magnitude. Precondition: x >= 0.
Rational sqrt_upper(const Rational& x);

/// A rational l <= sqrt(x), within a relative 2^-49 of it (same form). Precondition: x >= 0.
Rational sqrt_lower(const Rational& x);

}  // namespace cagecheck::detail
