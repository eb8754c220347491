// Clipping a slice's C-obstacles to a box about the start (docs/theory.md, "Over every
// orientation"). An outer set only has to contain the free set F(theta) of every orientation of its
// arc; declaring everything outside a box free keeps it a superset, so the part of each C-obstacle
// inside the box is enough for a cage proof as long as the start's component stays inside the box
// (one that reaches the box's edge joins the outside, is unbounded, and proves nothing). For a
// formation around the object the box holds a small part of every C-obstacle, and the slices
// and their links shrink accordingly (issue 7: cages were dominated by arrangement building).
#pragma once

#include "slice/cover_arrangement.hpp"

#include <optional>
#include <vector>

namespace cagecheck::detail {

/// An axis-parallel box [lo.x, hi.x] x [lo.y, hi.y], lo < hi in both coordinates.
struct Window {
  KPoint lo;
  KPoint hi;
};

/// The labelled boundary of the regions of `segments` (cover counts as in CoverArrangement)
/// intersected with the closed box: the parts of the segments inside it, with their labels, and
/// the stretches of the box's edges inside the regions, labelled with the regions' count on the
/// box's side. Cover counts are unchanged inside the box and 0 outside it, so the result
/// describes a subset of the regions. nullopt when a segment ends on a line of the box or
/// passes through a corner (positions where crossings are not transversal): keeping the
/// segments whole is then the caller's valid choice.
std::optional<std::vector<BoundarySegment>> clipped_to_window(
    const std::vector<BoundarySegment>& segments, const Window& window);

}  // namespace cagecheck::detail
