// Links between the outer slices of two neighbouring arcs through the hulls of each robot's two
// C-obstacles (docs/theory.md, "Links through hulls"), instead of the overlay of both slices.
#pragma once

#include "closure/arc_graph.hpp"

#include <optional>
#include <vector>

namespace cagecheck::detail {

/// The links between `a` and `b`, outer slices (footprints kept) of two arcs that share an
/// orientation theta*: per robot the hull H of both footprints lies in the robot's convex
/// C-obstacle at theta*, so G = the plane less every H contains F(theta*), and lies in both
/// slices' free sets; each component of G (one point of it) and each possibly isolated free
/// point of G joins the components of `a` and `b` that hold it. Every pair of components that
/// shares a point of F(theta*) is joined. Empty when a footprint is missing, or when a point of a
/// component of G is not in a component of both slices (never expected: the caller then uses the
/// overlay).
std::optional<std::vector<ArcLink>> hull_links(const ArcSlice& a, const ArcSlice& b,
                                               const Deadline& deadline);

}  // namespace cagecheck::detail
