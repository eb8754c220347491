// A cheap cull before exact tests: axis-parallel boxes in doubles that contain the exact sets
// they stand for. mpq_get_d errs by less than 2^-52 relative; every bound is widened by 1e-12
// relative (and 1e-300 absolute), and a gap must exceed the clearance by 1e-9 relative to count,
// margins many orders above the rounding of the few operations involved. So "boxes apart" proves
// that the exact sets are farther apart than the clearance along x or y, hence in distance: the
// cull only skips exact tests whose answer is "clear", it never decides "not clear" (used by the
// witness validator and the penetration test; DESIGN.md section 2: doubles never decide).
#pragma once

#include <cagecheck/scene.hpp>

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {

struct CertifiedBox {
  double xlo = 1e300, ylo = 1e300, xhi = -1e300, yhi = -1e300;
  void add(const Point2& p) {
    const double x = to_double(p.x), y = to_double(p.y);
    xlo = std::min(xlo, x);
    ylo = std::min(ylo, y);
    xhi = std::max(xhi, x);
    yhi = std::max(yhi, y);
  }
  CertifiedBox widened() const {
    auto down = [](double v) { return v - std::fabs(v) * 1e-12 - 1e-300; };
    auto up = [](double v) { return v + std::fabs(v) * 1e-12 + 1e-300; };
    return CertifiedBox{down(xlo), down(ylo), up(xhi), up(yhi)};
  }
};

inline CertifiedBox box_of(const Ring& ring) {
  CertifiedBox b;
  for (const Point2& p : ring) b.add(p);
  return b.widened();
}

inline CertifiedBox box_of(const Point2& a, const Point2& b) {
  CertifiedBox box;
  box.add(a);
  box.add(b);
  return box.widened();
}

/// The exact sets inside `a` and `b` are farther apart than `clearance` (>= 0).
inline bool apart(const CertifiedBox& a, const CertifiedBox& b, double clearance) {
  auto beyond = [clearance](double lo, double hi) {
    const double gap = lo - hi;
    return gap > clearance + 1e-9 * (1 + std::fabs(lo) + std::fabs(hi) + clearance);
  };
  return beyond(a.xlo, b.xhi) || beyond(b.xlo, a.xhi) || beyond(a.ylo, b.yhi) || beyond(b.ylo, a.yhi);
}

/// An upper bound on a nonnegative rational, for clearances (the cull must not under-estimate
/// them).
inline double upper(const Rational& v) { return to_double(v) * (1 + 1e-12) + 1e-300; }

}  // namespace cagecheck::detail
