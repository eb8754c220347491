// Closed intervals of doubles that hold an exact value, for filters in front of exact tests in
// the witness validator (docs/theory.md, "Exactness": doubles never decide). No CGAL and no
// rounding-mode switches: every operation rounds to nearest, which errs by at most half an ulp
// (or half the smallest subnormal), and then steps each end one ulp outward, so the exact result
// of exact operands inside the operands' intervals lies inside the result. An end that overflows
// or a NaN makes the interval the whole line, which decides nothing.
#pragma once

#include "geometry/quick_double.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagecheck::detail {

struct DoubleInterval {
  double lo = 0.0;
  double hi = 0.0;

  DoubleInterval() = default;
  /// Exactly `v` (a double is exact).
  explicit DoubleInterval(double v) : lo(v), hi(v) {}
  DoubleInterval(double lo_end, double hi_end) : lo(lo_end), hi(hi_end) {}
  /// An interval holding `v`: quick_double errs by less than 3 * 2^-52 relative, six ulps at
  /// most (or the smallest subnormal), covered by eight steps each way.
  static DoubleInterval of(const Rational& v) {
    double lo = quick_double(v), hi = lo;
    for (int k = 0; k < 8; ++k) {
      lo = std::nextafter(lo, -kInf);
      hi = std::nextafter(hi, kInf);
    }
    return outward_checked(lo, hi);
  }
  /// Every Bernstein-style test asks these two: "certainly >= 0" and "certainly < 0" (a whole
  /// line answers neither).
  bool certainly_nonnegative() const { return lo >= 0; }
  bool certainly_negative() const { return hi < 0; }

  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Ends computed to nearest, stepped one ulp outward; NaN or an infinite end: the whole line.
  static DoubleInterval outward(double lo, double hi) {
    return outward_checked(std::nextafter(lo, -kInf), std::nextafter(hi, kInf));
  }
  static DoubleInterval outward_checked(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return {-kInf, kInf};
    return {lo, hi};
  }
};

inline DoubleInterval operator+(const DoubleInterval& a, const DoubleInterval& b) {
  return DoubleInterval::outward(a.lo + b.lo, a.hi + b.hi);
}
inline DoubleInterval operator-(const DoubleInterval& a, const DoubleInterval& b) {
  return DoubleInterval::outward(a.lo - b.hi, a.hi - b.lo);
}
inline DoubleInterval operator*(const DoubleInterval& a, const DoubleInterval& b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  for (const double v : p) {
    if (std::isnan(v)) return {-DoubleInterval::kInf, DoubleInterval::kInf};
  }
  return DoubleInterval::outward(std::min({p[0], p[1], p[2], p[3]}),
                                 std::max({p[0], p[1], p[2], p[3]}));
}
inline DoubleInterval& operator+=(DoubleInterval& a, const DoubleInterval& b) {
  return a = a + b;
}

}  // namespace cagecheck::detail
