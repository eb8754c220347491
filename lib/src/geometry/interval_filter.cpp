#include "geometry/interval_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagecheck::detail {

Interval to_interval(const Rational& value) {
  // mpq_get_d truncates toward zero, so the true value lies within one ulp of it either way.
  const double d = value.get_d();
  const double lo = std::nextafter(d, -std::numeric_limits<double>::infinity());
  const double hi = std::nextafter(d, std::numeric_limits<double>::infinity());
  if (!std::isfinite(lo) || !std::isfinite(hi)) return Interval::largest();
  return Interval(lo, hi);
}

IntervalPoint to_interval(const Point2& p) {
  return IntervalPoint{to_interval(p.x), to_interval(p.y)};
}

namespace {

template <class I>
struct PointOf {
  I x;
  I y;
};

// The enclosure of the squared distance from p to segment ab for either interval type (the
// unprotected one only inside a rounding-mode guard).
template <class I>
I distance_squared(const PointOf<I>& p, const PointOf<I>& a, const PointOf<I>& b) {
  const I dx = b.x - a.x, dy = b.y - a.y;
  const I px = p.x - a.x, py = p.y - a.y;
  const I qx = p.x - b.x, qy = p.y - b.y;
  const I to_a = px * px + py * py;
  const I to_b = qx * qx + qy * qy;
  const I len2 = dx * dx + dy * dy;
  const I along = px * dx + py * dy;  // the projection parameter times len2
  if (CGAL::certainly(along <= 0)) return to_a;
  if (CGAL::certainly(along >= len2)) return to_b;
  // The distance to the segment is at least the distance to its line and at most the distance
  // to either end; when the projection certainly falls inside, it is the line distance.
  const I cross = px * dy - py * dx;
  if (CGAL::certainly(len2 > 0)) {
    const I line = CGAL::square(cross) / len2;
    if (CGAL::certainly(along >= 0) && CGAL::certainly(along <= len2)) return line;
    return I(line.inf(), std::min(to_a.sup(), to_b.sup()));
  }
  return I(0, std::min(to_a.sup(), to_b.sup()));
}

using Fast = CGAL::Interval_nt<false>;  // valid only while rounding is set upward
PointOf<Fast> fast(const IntervalPoint& p) {
  return {Fast(p.x.inf(), p.x.sup()), Fast(p.y.inf(), p.y.sup())};
}

}  // namespace

Interval squared_distance_to_segment(const IntervalPoint& p, const IntervalPoint& a,
                                     const IntervalPoint& b) {
  return distance_squared(PointOf<Interval>{p.x, p.y}, PointOf<Interval>{a.x, a.y},
                          PointOf<Interval>{b.x, b.y});
}

std::optional<bool> nearer_than(const IntervalPoint& p, const IntervalRegion& region,
                                const Interval& bound) {
  // One rounding-mode switch for the whole scan instead of one per operation (the protected
  // type's cost), and a stop at the first segment certainly nearer.
  const CGAL::Protect_FPU_rounding<true> upward;
  const PointOf<Fast> q = fast(p);
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : region.edges) {
    const Fast d = distance_squared(q, fast(a), fast(b));
    if (d.sup() < bound.inf()) return true;
    nearest = std::min(nearest, d.inf());
  }
  if (nearest > bound.sup()) return false;
  return std::nullopt;
}

std::optional<bool> covered_by_parity(const IntervalPoint& p, const IntervalRegion& region) {
  const CGAL::Protect_FPU_rounding<true> upward;  // one switch for the scan (see nearer_than)
  const PointOf<Fast> q = fast(p);
  bool inside = false;
  for (const auto& [ea, eb] : region.separating) {
    const PointOf<Fast> a = fast(ea), b = fast(eb);
    // Half-open rule: an end counts as above when its y is greater than p's.
    const CGAL::Uncertain<bool> a_above = a.y > q.y;
    const CGAL::Uncertain<bool> b_above = b.y > q.y;
    if (!CGAL::is_certain(a_above) || !CGAL::is_certain(b_above)) return std::nullopt;
    if (CGAL::get_certain(a_above) == CGAL::get_certain(b_above)) continue;
    // The crossing lies right of p iff p is left of the segment directed upward.
    const Fast orient = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    const CGAL::Uncertain<bool> left = orient > 0;
    if (!CGAL::is_certain(left) || CGAL::certainly(orient == 0)) return std::nullopt;
    if (CGAL::get_certain(left) == CGAL::get_certain(b_above)) inside = !inside;
  }
  return inside;
}

}  // namespace cagecheck::detail
