// An independent check that triangles tile a polygon exactly, so that the witness validator does
// not have to trust the triangulation it is handed.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <string>
#include <vector>

namespace cagecheck::detail {

/// Empty when `triangles` tile `polygon` exactly: each is counter-clockwise with positive area,
/// has polygon vertices as corners, contains no other polygon vertex, has no edge crossing a
/// polygon edge properly, and has its centroid strictly inside the polygon (so it lies inside);
/// their interiors are pairwise disjoint; their areas add up to the polygon's. Otherwise, what
/// failed.
std::string tiling_problem(const PolygonWithHoles& polygon, const std::vector<Ring>& triangles);

}  // namespace cagecheck::detail
