// What a cage proof reports (docs/theory.md, "The graph, and the two proofs", "Closure" and
// "Cage window"): the orientations the outer graph reaches (a full turn or [min, max]), the
// displacement bounded above by the farthest vertex of the components reached and below by the
// start slice's inner component; and the box of the windowed outer model.
#pragma once

#include "closure/arc_graph.hpp"
#include "closure/lifted_reach.hpp"

#include <optional>

namespace cagecheck::detail {

/// The cage window's box: about the start, wider than the start's free component at theta = 0
/// reaches (its inner bound) by a factor, and by rho / 4 for what turning may add; empty when
/// that component is unbounded or missing. `half_width` receives the box's half-width.
std::optional<Window> cage_window(ArcSlices& slices, const KPoint& start, const Rational& rho,
                                  double& half_width);

/// The box of half-width `half` about `start`, its lines on the window's grid, rounded outwards;
/// empty when the start is not strictly inside or the numbers are out of range.
std::optional<Window> window_about(const KPoint& start, double half);

/// How far the start slice's inner component reaches from `start` (every point of it is reached
/// by translating at theta = 0), rounded down; 0 when no component holds the start.
double start_slice_reach(ArcSlices& slices, const KPoint& start);

/// `report` made the cage that the search `outer` (no escaping node) proves; `lift` is its
/// lifted_reach, which bounds the orientations.
VerifyReport cage_report(const ArcSearch& outer, const LiftedReach& lift,
                         const ArcPartition& partition, ArcSlices& slices, const KPoint& start,
                         double window_half_width, VerifyReport report);

}  // namespace cagecheck::detail
