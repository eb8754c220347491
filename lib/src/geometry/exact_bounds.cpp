#include "geometry/exact_bounds.hpp"

#include <stdexcept>

namespace cagecheck::detail {
namespace {

// sqrt(x) scaled by 2^m lies in [2^50, 2^52) for this m, so that the bounds below carry 51 to 53
// significant bits (exact doubles where the exponent allows): sqrt(p/q) is about
// 2^((bits(p) - bits(q)) / 2).
long scale_exponent(const Rational& x) {
  const long bits_p = static_cast<long>(mpz_sizeinbase(x.get_num_mpz_t(), 2));
  const long bits_q = static_cast<long>(mpz_sizeinbase(x.get_den_mpz_t(), 2));
  const long d = bits_p - bits_q;
  const long e = d >= 0 ? d / 2 : -((-d + 1) / 2);  // floor(d / 2)
  return 51 - e;
}

// x * 4^m, rounded up (round_up) or down to an integer.
mpz_class scaled_integer(const Rational& x, long m, bool round_up) {
  mpz_class num = x.get_num(), den = x.get_den();
  if (m >= 0) {
    num <<= static_cast<mp_bitcnt_t>(2 * m);
  } else {
    den <<= static_cast<mp_bitcnt_t>(-2 * m);
  }
  mpz_class out;
  if (round_up) {
    mpz_cdiv_q(out.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  } else {
    mpz_fdiv_q(out.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  }
  return out;
}

// s / 2^m as a rational (m may be negative).
Rational unscaled(const mpz_class& s, long m) {
  Rational out(s);
  if (m >= 0) {
    mpq_div_2exp(out.get_mpq_t(), out.get_mpq_t(), static_cast<mp_bitcnt_t>(m));
  } else {
    mpq_mul_2exp(out.get_mpq_t(), out.get_mpq_t(), static_cast<mp_bitcnt_t>(-m));
  }
  return out;
}

}  // namespace

// Integer square roots in GMP: no floating point, so no overflow, underflow or iteration,
// whatever the magnitude of x (issue 18: a double start and a multiplicative loop hung on 1e155).
Rational sqrt_upper(const Rational& x) {
  if (x < 0) throw std::invalid_argument("sqrt_upper: negative argument");
  if (x == 0) return Rational(0);
  const long m = scale_exponent(x);
  const mpz_class a = scaled_integer(x, m, true);  // a >= x 4^m
  mpz_class s;
  mpz_sqrt(s.get_mpz_t(), a.get_mpz_t());
  if (s * s < a) s += 1;  // s >= sqrt(a) >= sqrt(x) 2^m
  return unscaled(s, m);
}

Rational sqrt_lower(const Rational& x) {
  if (x < 0) throw std::invalid_argument("sqrt_lower: negative argument");
  if (x == 0) return Rational(0);
  const long m = scale_exponent(x);
  const mpz_class a = scaled_integer(x, m, false);  // a <= x 4^m
  mpz_class s;
  mpz_sqrt(s.get_mpz_t(), a.get_mpz_t());  // s <= sqrt(a) <= sqrt(x) 2^m
  return unscaled(s, m);
}

}  // namespace cagecheck::detail
