// Exact rotations from Pythagorean triples, their angles bounded with outward-rounded MPFR
// arithmetic (docs/theory.md, "Exactness": "its angle is known only within an interval").
#include <cagecheck/geometry/rotation.hpp>

#include <mpfr.h>

#include <cmath>
#include <stdexcept>

namespace cagecheck {
namespace {

constexpr mpfr_prec_t kPrecision = 160;

// RAII wrapper around one MPFR variable.
class Mpfr {
 public:
  Mpfr() { mpfr_init2(value_, kPrecision); }
  ~Mpfr() { mpfr_clear(value_); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
  mpfr_ptr get() { return value_; }

 private:
  mpfr_t value_;
};

// The simplest rational (smallest denominator, then numerator) in [lo, hi], 0 <= lo <= hi.
Rational simplest_nonnegative(const Rational& lo, const Rational& hi) {
  mpz_class fl;
  mpz_fdiv_q(fl.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
  if (Rational(fl) == lo) return Rational(fl);
  if (Rational(fl + 1) <= hi) return Rational(fl + 1);
  const Rational inner = simplest_nonnegative(1 / (hi - fl), 1 / (lo - fl));
  Rational out = Rational(fl) + 1 / inner;
  out.canonicalize();
  return out;
}

Rational simplest_in(const Rational& lo, const Rational& hi) {
  if (lo <= 0 && hi >= 0) return Rational(0);
  if (hi < 0) return -simplest_nonnegative(-hi, -lo);
  return simplest_nonnegative(lo, hi);
}

// Rigorous bounds on 2 atan(t) + quarter_turns * pi / 2, rounded outward to doubles.
void angle_bounds(const Rational& t, long quarter_turns, double& lower, double& upper) {
  Mpfr lo, hi, pi_lo, pi_hi, term;
  mpfr_set_q(lo.get(), t.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(hi.get(), t.get_mpq_t(), MPFR_RNDU);
  mpfr_atan(lo.get(), lo.get(), MPFR_RNDD);
  mpfr_atan(hi.get(), hi.get(), MPFR_RNDU);
  mpfr_mul_ui(lo.get(), lo.get(), 2, MPFR_RNDD);
  mpfr_mul_ui(hi.get(), hi.get(), 2, MPFR_RNDU);
  mpfr_const_pi(pi_lo.get(), MPFR_RNDD);
  mpfr_const_pi(pi_hi.get(), MPFR_RNDU);
  // quarter_turns * pi / 2: the smaller product bounds below, whatever the sign.
  mpfr_mul_si(term.get(), quarter_turns >= 0 ? pi_lo.get() : pi_hi.get(), quarter_turns, MPFR_RNDD);
  mpfr_div_ui(term.get(), term.get(), 2, MPFR_RNDD);
  mpfr_add(lo.get(), lo.get(), term.get(), MPFR_RNDD);
  mpfr_mul_si(term.get(), quarter_turns >= 0 ? pi_hi.get() : pi_lo.get(), quarter_turns, MPFR_RNDU);
  mpfr_div_ui(term.get(), term.get(), 2, MPFR_RNDU);
  mpfr_add(hi.get(), hi.get(), term.get(), MPFR_RNDU);
  lower = mpfr_get_d(lo.get(), MPFR_RNDD);
  upper = mpfr_get_d(hi.get(), MPFR_RNDU);
}

ExactRotation from_half_tangent(const Rational& t, long quarter_turns) {
  // cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2): exactly on the unit circle.
  const Rational den = 1 + t * t;
  Rational c = (1 - t * t) / den;
  Rational s = 2 * t / den;
  long k = quarter_turns % 4;
  if (k < 0) k += 4;
  for (long i = 0; i < k; ++i) {
    const Rational turned_c = -s;
    s = c;
    c = turned_c;
  }
  ExactRotation rotation;
  rotation.cos = c;
  rotation.sin = s;
  angle_bounds(t, quarter_turns, rotation.angle_lower, rotation.angle_upper);
  return rotation;
}

}  // namespace

Point2 ExactRotation::apply(const Point2& v) const {
  return Point2{cos * v.x - sin * v.y, sin * v.x + cos * v.y};
}

ExactRotation identity_rotation() {
  return ExactRotation{};
}

double angle_error_bound(const ExactRotation& rotation, double radians) {
  // Doubles are exact in 160-bit MPFR numbers; only the subtractions round (upward).
  Mpfr above, below, target, bound;
  mpfr_set_d(target.get(), radians, MPFR_RNDN);
  mpfr_set_d(above.get(), rotation.angle_upper, MPFR_RNDN);
  mpfr_set_d(below.get(), rotation.angle_lower, MPFR_RNDN);
  mpfr_sub(above.get(), above.get(), target.get(), MPFR_RNDU);
  mpfr_sub(below.get(), target.get(), below.get(), MPFR_RNDU);
  mpfr_max(bound.get(), above.get(), below.get(), MPFR_RNDU);
  if (mpfr_sgn(bound.get()) < 0) mpfr_set_zero(bound.get(), 1);
  return mpfr_get_d(bound.get(), MPFR_RNDU);
}

ExactRotation rotation_near(double radians, double tolerance) {
  if (!std::isfinite(radians)) throw std::invalid_argument("rotation_near: angle is not finite");
  if (!(tolerance >= 1e-15 && tolerance <= 0.1)) {
    throw std::invalid_argument("rotation_near: tolerance must be in [1e-15, 0.1]");
  }
  // Exact quarter turns first, so that the half tangent stays in [-tan(pi/8), tan(pi/8)].
  const double quarter = M_PI / 2;
  const long k = std::lround(radians / quarter);
  const double phi = radians - static_cast<double>(k) * quarter;
  // The search interval is computed in doubles, so aim inside the tolerance and check the result
  // rigorously; shrink the aim if rounding pushed the candidate out.
  double aim = 0.5 * tolerance;
  for (int attempt = 0; attempt < 30; ++attempt, aim *= 0.5) {
    const Rational lo(std::tan(0.5 * (phi - aim)));
    const Rational hi(std::tan(0.5 * (phi + aim)));
    const ExactRotation candidate = from_half_tangent(simplest_in(lo, hi), k);
    if (angle_error_bound(candidate, radians) <= tolerance) return candidate;
  }
  throw std::runtime_error("rotation_near: no rational rotation found within tolerance");
}

}  // namespace cagecheck
