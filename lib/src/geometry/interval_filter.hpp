// Interval filter for the decentralized pair test (docs/theory.md, "Exactness": exact decisions).
// The enclosures are computed with CGAL's protected interval arithmetic, so every "certainly" below
// is a proof; where an interval decision is uncertain the caller falls back to exact rationals.
// The test then decides exactly as before, only faster where the answer is clear.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <CGAL/Interval_nt.h>

#include <optional>
#include <utility>
#include <vector>

namespace cagecheck::detail {

using Interval = CGAL::Interval_nt<true>;  // protected: sets and restores the rounding mode itself

struct IntervalPoint {
  Interval x;
  Interval y;
};

Interval to_interval(const Rational& value);
IntervalPoint to_interval(const Point2& p);

/// An enclosure of the squared distance from p to the closed segment ab (a != b).
Interval squared_distance_to_segment(const IntervalPoint& p, const IntervalPoint& a,
                                     const IntervalPoint& b);

/// A region bounded by segments (each with its covered sides) whose membership test is decided
/// by crossing parity: only segments with one covered side flip it (slits do not).
struct IntervalRegion {
  std::vector<std::pair<IntervalPoint, IntervalPoint>> edges;       ///< every boundary segment
  std::vector<std::pair<IntervalPoint, IntervalPoint>> separating;  ///< those with one covered side
};

/// Whether the distance from p to the nearest boundary segment is certainly below (true) or
/// certainly above (false) sqrt(bound); empty when uncertain. Stops at the first segment
/// certainly nearer, so a near point costs a fraction of the full scan.
std::optional<bool> nearer_than(const IntervalPoint& p, const IntervalRegion& region,
                                const Interval& bound);

/// Whether p, known to lie on no boundary segment, is in the covered region (ray to +x, parity of
/// the separating segments it crosses); empty when an interval comparison is uncertain.
std::optional<bool> covered_by_parity(const IntervalPoint& p, const IntervalRegion& region);

}  // namespace cagecheck::detail
