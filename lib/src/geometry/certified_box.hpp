// A cheap cull before exact tests: axis-parallel boxes in doubles that contain the exact sets
// they stand for. quick_double errs by less than 3 * 2^-52 relative (or 2^-1074 absolute); every
// bound is widened by 1e-12 relative (and 1e-300 absolute), and a gap must exceed the clearance by
// 1e-9 relative to count, margins many orders above the rounding of the few operations involved. So
// "boxes apart" proves that the exact sets are farther apart than the clearance along x or y, hence
// in distance: the cull only skips exact tests whose answer is "clear", it never decides "not
// clear" (used by the witness validator and the penetration test; docs/theory.md, "Exactness":
// doubles never decide).
#pragma once

#include "geometry/quick_double.hpp"

#include <cagecheck/geometry/polygon.hpp>

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {

struct CertifiedBox {
  double xlo = 1e300, ylo = 1e300, xhi = -1e300, yhi = -1e300;
  void add(const Point2& p) {
    const double x = quick_double(p.x), y = quick_double(p.y);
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
  return beyond(a.xlo, b.xhi) || beyond(b.xlo, a.xhi) || beyond(a.ylo, b.yhi) ||
         beyond(b.ylo, a.yhi);
}

/// The convex ring lies strictly to the right of the directed line p -> q, farther from it than
/// `clearance` (>= 0). Each vertex w gives det = cross(q - p, w - p), which errs by at most
/// 64 u S^2 (u = 2^-52, S the largest |coordinate| in doubles; the same count as
/// geom::orientation's filter) and |q - p|^2 by less than 80 u S^2; distance = |det| / |q - p|.
/// Bounds of 80 u S^2 and 1e-9 relative slack keep far above the rounding of the few remaining
/// operations, so a `true` is proven and a doubt answers `false` (the exact test then decides).
inline bool right_of_line(const Point2& p, const Point2& q, const Ring& convex, double clearance) {
  const double px = quick_double(p.x), py = quick_double(p.y);
  const double qx = quick_double(q.x), qy = quick_double(q.y);
  double s = std::max({std::fabs(px), std::fabs(py), std::fabs(qx), std::fabs(qy)});
  for (const Point2& w : convex)
    s = std::max({s, std::fabs(quick_double(w.x)), std::fabs(quick_double(w.y))});
  if (!(s >= 1e-140 && s <= 1e140)) return false;
  const double dx = qx - px, dy = qy - py;
  const double error = 80 * 0x1p-52 * s * s;
  const double length = std::sqrt(dx * dx + dy * dy + error) * (1 + 1e-12);
  const double needed = (error + clearance * length) * (1 + 1e-9) + 1e-300;
  for (const Point2& w : convex) {
    const double det = dx * (quick_double(w.y) - py) - dy * (quick_double(w.x) - px);
    if (!(det < -needed)) return false;
  }
  return true;
}

/// The convex ring lies strictly on one side of the line through p and q, farther from it than
/// `clearance` (>= 0), so farther than that from the segment [p, q] too: a cull for long
/// translations, whose boxes are large (right_of_line either way round).
inline bool beyond_line(const Point2& p, const Point2& q, const Ring& convex, double clearance) {
  return right_of_line(p, q, convex, clearance) || right_of_line(q, p, convex, clearance);
}

/// Two counter-clockwise convex rings are farther apart than `clearance` (>= 0): one lies to the
/// right of an edge of the other by more than that, and the other lies on that edge's left (a
/// convex counter-clockwise ring is on the closed left of each of its edges). A `false` proves
/// nothing (the nearest features may be two corners): the exact test decides.
inline bool convex_apart(const Ring& a, const Ring& b, double clearance) {
  for (int pass = 0; pass < 2; ++pass) {
    const Ring& own = pass == 0 ? a : b;
    const Ring& other = pass == 0 ? b : a;
    for (std::size_t i = 0; i < own.size(); ++i) {
      if (right_of_line(own[i], own[(i + 1) % own.size()], other, clearance)) return true;
    }
  }
  return false;
}

/// An upper bound on a nonnegative rational, for clearances (the cull must not under-estimate
/// them).
inline double upper(const Rational& v) {
  return quick_double(v) * (1 + 1e-12) + 1e-300;
}

}  // namespace cagecheck::detail
