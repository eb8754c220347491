// Outward-rounded interval arithmetic on rationals; square roots and cosines through MPFR, whose
// functions are correctly rounded in the direction asked (so each end is a proven bound).
#include "geometry/rational_interval.hpp"

#include <mpfr.h>

#include <algorithm>

namespace cagecheck::detail {
namespace {

// One MPFR variable of a given precision.
class Mpfr {
 public:
  explicit Mpfr(long bits) { mpfr_init2(value_, static_cast<mpfr_prec_t>(bits)); }
  ~Mpfr() { mpfr_clear(value_); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
  mpfr_ptr get() { return value_; }

  Rational rational() {
    Rational out;
    mpfr_get_q(out.get_mpq_t(), value_);
    return out;
  }

 private:
  mpfr_t value_;
};

Rational rounded(const Rational& v, long bits, mpfr_rnd_t direction) {
  Mpfr m(bits);
  mpfr_set_q(m.get(), v.get_mpq_t(), direction);
  return m.rational();
}

Rational root(const Rational& v, long bits, mpfr_rnd_t direction) {
  Mpfr m(bits);
  mpfr_set_q(m.get(), v.get_mpq_t(), direction);
  mpfr_sqrt(m.get(), m.get(), direction);
  return m.rational();
}

}  // namespace

RationalInterval operator+(const RationalInterval& a, const RationalInterval& b) {
  return {a.lo + b.lo, a.hi + b.hi};
}

RationalInterval operator-(const RationalInterval& a, const RationalInterval& b) {
  return {a.lo - b.hi, a.hi - b.lo};
}

RationalInterval operator-(const RationalInterval& a) {
  return {-a.hi, -a.lo};
}

RationalInterval operator*(const RationalInterval& a, const RationalInterval& b) {
  const Rational p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(std::begin(p), std::end(p)),
          *std::max_element(std::begin(p), std::end(p))};
}

RationalInterval operator/(const RationalInterval& a, const RationalInterval& b) {
  return a * RationalInterval{1 / b.hi, 1 / b.lo};
}

RationalInterval square(const RationalInterval& a) {
  const Rational l = a.lo * a.lo, h = a.hi * a.hi;
  if (a.lo <= 0 && a.hi >= 0) return {0, std::max(l, h)};
  return {std::min(l, h), std::max(l, h)};
}

RationalInterval rounded_out(const RationalInterval& a, long bits) {
  if (a.is_exact()) return a;  // exact stays exact (an exact 1 decides a half turn)
  return {rounded(a.lo, bits, MPFR_RNDD), rounded(a.hi, bits, MPFR_RNDU)};
}

RationalInterval sqrt_of(const RationalInterval& a, long bits) {
  const Rational lo = a.lo > 0 ? a.lo : Rational(0);
  const Rational hi = a.hi > 0 ? a.hi : Rational(0);
  return {root(lo, bits, MPFR_RNDD), root(hi, bits, MPFR_RNDU)};
}

std::optional<RationalInterval> cos_degrees(const Rational& degrees, long bits) {
  // The angle reduced to [0, 360) exactly.
  mpz_class turns;
  const Rational q = degrees / 360;
  mpz_fdiv_q(turns.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  const Rational d = degrees - 360 * Rational(turns);
  if (d == 0) return RationalInterval::exactly(1);
  if (d == 90 || d == 270) return RationalInterval::exactly(0);
  if (d == 180) return RationalInterval::exactly(-1);
  // Radians in [lo, hi], strictly inside (0, 2 pi). cos falls on [0, pi] and rises on [pi, 2 pi]:
  // where [lo, hi] lies on one side of pi its ends bound it.
  Mpfr pi_lo(bits), pi_hi(bits), lo(bits), hi(bits), limit(bits);
  mpfr_const_pi(pi_lo.get(), MPFR_RNDD);
  mpfr_const_pi(pi_hi.get(), MPFR_RNDU);
  const Rational fraction = d / 180;
  mpfr_mul_q(lo.get(), pi_lo.get(), fraction.get_mpq_t(), MPFR_RNDD);
  mpfr_mul_q(hi.get(), pi_hi.get(), fraction.get_mpq_t(), MPFR_RNDU);
  mpfr_mul_ui(limit.get(), pi_lo.get(), 2, MPFR_RNDD);
  if (mpfr_cmp(hi.get(), limit.get()) >= 0) return std::nullopt;
  if (mpfr_cmp(hi.get(), pi_lo.get()) >= 0 && mpfr_cmp(lo.get(), pi_hi.get()) <= 0)
    return std::nullopt;
  Rational ends_down[2], ends_up[2];
  mpfr_ptr ends[2] = {lo.get(), hi.get()};
  for (int i = 0; i < 2; ++i) {
    Mpfr down(bits), up(bits);
    mpfr_cos(down.get(), ends[i], MPFR_RNDD);
    mpfr_cos(up.get(), ends[i], MPFR_RNDU);
    ends_down[i] = down.rational();
    ends_up[i] = up.rational();
  }
  return RationalInterval{std::min(ends_down[0], ends_down[1]), std::max(ends_up[0], ends_up[1])};
}

std::optional<RationalInterval> sin_degrees(const Rational& degrees, long bits) {
  return cos_degrees(degrees - 90, bits);  // sin x = cos(x - 90 degrees)
}

}  // namespace cagecheck::detail
