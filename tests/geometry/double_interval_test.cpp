// Intervals of doubles stepped outward (geometry/double_interval.hpp): every result holds the
// exact result of exact operands, at every scale, and overflow decides nothing.
#include "geometry/double_interval.hpp"
#include "support/fraction.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace cagecheck;
using detail::DoubleInterval;

namespace {

bool holds(const DoubleInterval& i, const Rational& v) {
  return Rational(i.lo) <= v && v <= Rational(i.hi);
}

}  // namespace

TEST_CASE("double intervals hold the exact results of their operations", "[geometry][interval]") {
  std::mt19937_64 random(40403);
  std::uniform_int_distribution<long> part(-1000000007L, 1000000007L);
  std::uniform_int_distribution<long> denominator(1, 999999937L);
  int checked = 0;
  for (const int exponent : {-1060, -300, -20, 0, 20, 300}) {
    for (int trial = 0; trial < 200; ++trial) {
      Rational scale = 1;
      mpq_mul_2exp(scale.get_mpq_t(), scale.get_mpq_t(), static_cast<unsigned>(std::abs(exponent)));
      if (exponent < 0) scale = 1 / scale;
      const Rational a = scale * Rational(part(random), denominator(random));
      const Rational b = Rational(part(random), denominator(random));
      const Rational c = scale * Rational(part(random), denominator(random));
      const DoubleInterval ia = DoubleInterval::of(a), ib = DoubleInterval::of(b),
                           ic = DoubleInterval::of(c);
      REQUIRE(holds(ia, a));
      CHECK(holds(ia + ic, a + c));
      CHECK(holds(ia - ic, a - c));
      CHECK(holds(ia * ib, a * b));
      // A chain, as the validator's polynomials make them.
      CHECK(holds(ia * ib - ic * ib + ia, a * b - c * b + a));
      ++checked;
    }
  }
  CHECK(checked == 6 * 200);
  // Small enough to decide: an interval about a value of moderate size is a few ulps wide.
  const DoubleInterval third = DoubleInterval::of(Rational(1, 3));
  CHECK(third.hi - third.lo < 1e-14);
  CHECK(third.certainly_nonnegative());
  CHECK((DoubleInterval(0) - third).certainly_negative());
}

TEST_CASE("a double interval that overflows is the whole line and decides nothing",
          "[geometry][interval]") {
  const DoubleInterval big(1e300);
  const DoubleInterval square = big * big;
  CHECK_FALSE(square.certainly_nonnegative());
  CHECK_FALSE(square.certainly_negative());
  const DoubleInterval line(-std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity());
  const DoubleInterval product = line * DoubleInterval(0);  // inf * 0: NaN
  CHECK_FALSE(product.certainly_nonnegative());
  CHECK_FALSE(product.certainly_negative());
  CHECK_FALSE((line - line).certainly_nonnegative());
}
