#include "exact_bounds.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cagecheck::detail {

Rational sqrt_upper(const Rational& x) {
  if (x < 0) throw std::invalid_argument("sqrt_upper: negative argument");
  if (x == 0) return Rational(0);
  // The double estimate is only a start; the bound is checked exactly and raised until it holds.
  double s = std::sqrt(x.get_d());
  if (!(s > 0) || !std::isfinite(s)) s = 1.0;
  Rational u(std::nextafter(s, std::numeric_limits<double>::infinity()));
  while (u * u < x) u *= Rational(1000001, 1000000);
  return u;
}

Rational sqrt_lower(const Rational& x) {
  if (x < 0) throw std::invalid_argument("sqrt_lower: negative argument");
  if (x == 0) return Rational(0);
  double s = std::sqrt(x.get_d());
  if (!(s > 0) || !std::isfinite(s)) s = 1.0;
  Rational l(std::nextafter(s, 0.0));
  while (l * l > x) l *= Rational(999999, 1000000);
  return l;
}

}  // namespace cagecheck::detail
