// n/d as a canonical rational for tests that build scenes in code: GMP's two-integer
// constructor keeps 4/8 as it is, and GMP's operations expect canonical operands (an energy
// test's gravity of 0/10 crashed an exact sweep).
#pragma once

#include <cagecheck/geometry/rational.hpp>

namespace cagecheck::test {

inline Rational fraction(long numerator, long denominator) {
  Rational q(numerator, denominator);
  q.canonicalize();
  return q;
}

}  // namespace cagecheck::test
