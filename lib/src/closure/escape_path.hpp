// A path inside one free component of a slice, for the translation legs of an escape witness
// (docs/theory.md, "Over every orientation": "inside a component the object translates at the
// sample").
#pragma once

#include "slice/cover_arrangement.hpp"

#include <optional>
#include <vector>

namespace cagecheck::detail {

/// Waypoints from `from` to `to`, both in layer-0 component `component` of `arrangement`, such
/// that each segment between consecutive waypoints lies in the closure of one free cell of a
/// constrained triangulation of the arrangement (triangles, edges and vertices are convex, and
/// the closure of a free cell is free). The triangulation spans the square of half-size
/// `half_size` about `centre`, which must hold the whole arrangement and both points. Empty when
/// no path is found (the points are not in the component). `deadline` is checked as the
/// triangulation is built and searched.
std::optional<std::vector<KPoint>> path_in_component(const CoverArrangement& arrangement,
                                                     std::size_t component, const KPoint& from,
                                                     const KPoint& to, const KPoint& centre,
                                                     const FT& half_size,
                                                     const Deadline& deadline = {});

}  // namespace cagecheck::detail
