// The orientations a search of the arc graph reaches, lifted off the arcs' period
// (docs/theory.md, "Symmetric objects", "Orientations reached"). The arcs cover one period T of
// the object's symmetry (the whole circle when it has none), and a link from the last arc to the
// first crosses its end: the object has turned by T more. Following each link's turn tells which
// real orientations the search's components hold — a symmetric plate whose graph reaches every
// arc of its half turn may still turn only from -111 to 111 degrees, as a robot in one of its
// holes must stay there.
#pragma once

#include "closure/arc_graph.hpp"

#include <set>
#include <utility>

namespace cagecheck::detail {

/// An arc (`first`; 0: the start slice) and its sheet (`second`): the real orientations of the
/// arc's copy `sheet` periods up, [lo + sheet T, hi + sheet T].
using SheetArc = std::pair<std::size_t, int>;

struct LiftedReach {
  /// Every arc of the search's nodes, at each sheet it is reached at (the start slice at sheet 0).
  std::set<SheetArc> arcs;
  /// A component is reached at two sheets: the motion between them repeats without end, so the
  /// object turns every way (the search stopped there; `arcs` is not complete then).
  bool loops = false;
  /// Every arc of the period is reached, at some sheet: every placement of the object's occupied
  /// set is reached (for an object without symmetry, every orientation).
  bool full_period = false;
  /// The reached arcs (not the start slice) of the lowest and highest real orientations (when
  /// not `loops`; {0, 0} when only the start slice is reached).
  SheetArc lowest{0, 0}, highest{0, 0};
};

/// The lift of `search` (of ArcGraph::Extent::Everything, or one that found no escaping node),
/// through the links `graph` holds.
LiftedReach lifted_reach(const ArcSearch& search, const ArcPartition& partition, ArcGraph& graph);

/// Bounds of the real orientation `x + sheet T` (x a double of an arc's end, T the period):
/// `up` is at least it, `down` at most it.
double lifted_up(double x, int sheet, const ArcPartition& partition);
double lifted_down(double x, int sheet, const ArcPartition& partition);

/// Every orientation of the circle lies in the lifted reach: it loops, or its run of arcs holds
/// as many as cover the circle (decided on the arcs' positions, exactly). Of the outer graph:
/// the object may turn a full circle; of the inner graph: it can.
bool full_turn(const LiftedReach& lift, const ArcPartition& partition);

/// The arcs as copies over the circle, for the report's pictures: (arc, copy) with copy in
/// [0, symmetry), every copy of every arc when the reach is a full turn.
std::set<SheetArc> reached_copies(const LiftedReach& lift, const ArcPartition& partition);

}  // namespace cagecheck::detail
