#include "interval_filter.hpp"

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

IntervalPoint to_interval(const Point2& p) { return IntervalPoint{to_interval(p.x), to_interval(p.y)}; }

Interval squared_distance_to_segment(const IntervalPoint& p, const IntervalPoint& a, const IntervalPoint& b) {
  const Interval dx = b.x - a.x, dy = b.y - a.y;
  const Interval px = p.x - a.x, py = p.y - a.y;
  const Interval qx = p.x - b.x, qy = p.y - b.y;
  const Interval to_a = px * px + py * py;
  const Interval to_b = qx * qx + qy * qy;
  const Interval len2 = dx * dx + dy * dy;
  const Interval along = px * dx + py * dy;  // the projection parameter times len2
  if (CGAL::certainly(along <= 0)) return to_a;
  if (CGAL::certainly(along >= len2)) return to_b;
  // The distance to the segment is at least the distance to its line and at most the distance
  // to either end; when the projection certainly falls inside, it is the line distance.
  const Interval cross = px * dy - py * dx;
  if (CGAL::certainly(len2 > 0)) {
    const Interval line = CGAL::square(cross) / len2;
    if (CGAL::certainly(along >= 0) && CGAL::certainly(along <= len2)) return line;
    return Interval(line.inf(), std::min(to_a.sup(), to_b.sup()));
  }
  return Interval(0, std::min(to_a.sup(), to_b.sup()));
}

Interval squared_distance_to_boundary(const IntervalPoint& p, const IntervalRegion& region) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : region.edges) {
    const Interval d = squared_distance_to_segment(p, a, b);
    lo = std::min(lo, d.inf());
    hi = std::min(hi, d.sup());
  }
  return Interval(lo, hi);
}

std::optional<bool> covered_by_parity(const IntervalPoint& p, const IntervalRegion& region) {
  bool inside = false;
  for (const auto& [a, b] : region.separating) {
    // Half-open rule: an end counts as above when its y is greater than p's.
    const CGAL::Uncertain<bool> a_above = a.y > p.y;
    const CGAL::Uncertain<bool> b_above = b.y > p.y;
    if (!CGAL::is_certain(a_above) || !CGAL::is_certain(b_above)) return std::nullopt;
    if (CGAL::get_certain(a_above) == CGAL::get_certain(b_above)) continue;
    // The crossing lies right of p iff p is left of the segment directed upward.
    const Interval orient = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    const CGAL::Uncertain<bool> left = orient > 0;
    if (!CGAL::is_certain(left) || CGAL::certainly(orient == 0)) return std::nullopt;
    if (CGAL::get_certain(left) == CGAL::get_certain(b_above)) inside = !inside;
  }
  return inside;
}

}  // namespace cagecheck::detail
