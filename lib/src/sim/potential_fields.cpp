#include <cagecheck/sim/potential_fields.hpp>

#include "closure/float_model.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck {

Vec2 approach_force(Vec2 p, Vec2 p_d, int k) {
  const Vec2 d = p - p_d;
  const double n = norm(d);
  return -std::pow(n, 2 * k - 1) * d;
}

Vec2 pair_force(Vec2 p_i, Vec2 p_j, double separation, int k, double sensor_range) {
  const Vec2 d = p_i - p_j;
  const double n = norm(d);
  if (n > sensor_range || n == 0) return {};
  return -((std::pow(n, 2 * k) - std::pow(separation, 2 * k)) / n) * d;
}

Vec2 spin_force(Vec2 approach, Vec2 from_centre, double beta_spin) {
  // Of the two perpendiculars of the approach force, the one that turns counter-clockwise about
  // the object's centre, whether the robot is outside its curve (force inwards) or inside it.
  Vec2 t{-approach.y, approach.x};
  if (norm(t) < 1e-12) t = Vec2{-from_centre.y, from_centre.x};
  if (from_centre.x * t.y - from_centre.y * t.x < 0) t = -1.0 * t;
  const double n = norm(t);
  if (n == 0) return {};
  return (beta_spin / n) * t;
}

StandoffCurve::StandoffCurve(const std::vector<Vec2>& outer, double offset)
    : outer_(outer), offset_(offset) {
  for (const Vec2& v : outer_) reach_ = std::max(reach_, norm(v));
  reach_ += offset_ + 1;
  constexpr int kSamples = 1440;
  Vec2 previous = at(0);
  for (int s = 1; s <= kSamples; ++s) {
    const Vec2 p = at(2 * M_PI * s / kSamples);
    length_ += norm(p - previous);
    previous = p;
  }
}

double StandoffCurve::signed_distance(Vec2 p) const {
  double d = HUGE_VAL;
  for (std::size_t i = 0; i < outer_.size(); ++i)
    d = std::min(d, detail::distance_to_segment(p, outer_[i], outer_[(i + 1) % outer_.size()]));
  return detail::inside_ring(p, outer_) ? -d : d;
}

Vec2 StandoffCurve::at(double bearing) const {
  // Bisection on the ray: inside the grown object up to one distance, outside beyond it (star-
  // shaped about the centre).
  const Vec2 u{std::cos(bearing), std::sin(bearing)};
  double lo = 0, hi = reach_;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (signed_distance(mid * u) < offset_ ? lo : hi) = mid;
  }
  return lo * u;
}

}  // namespace cagecheck
