// Rational upper bounds of irrational quantities (DESIGN.md section 2: doubles never decide).
#pragma once

#include <cagecheck/rational.hpp>

namespace cagecheck::detail {

/// A rational u >= sqrt(x), within a relative 1e-12 or so of it. Precondition: x >= 0.
Rational sqrt_upper(const Rational& x);

/// A rational l <= sqrt(x), close to it. Precondition: x >= 0.
Rational sqrt_lower(const Rational& x);

}  // namespace cagecheck::detail
