// The grid baseline (issue 7): the (x, y, theta) configuration space rasterized, each cell free
// when the pose at its centre is, and a flood fill from the start's cell over face neighbours
// (theta wraps). Escapes when the fill reaches a cell whose centre is beyond the escape radius.
// What a researcher without exact geometry would run; it can be wrong both ways (a passage
// narrower than a cell is missed, a wall thinner than a cell is crossed).
#pragma once

#include "pose_checker.hpp"

#include <cstddef>

namespace cagecheck::bench {

struct GridResult {
  bool escapes = false;
  std::size_t cells = 0;       ///< cells in the grid
  std::size_t free_cells = 0;  ///< cells tested free
  std::size_t reached = 0;     ///< cells reached by the fill
  double seconds = 0;
};

/// `cells_xy` cells along x and along y over the square of half-side 1.05 escape radius about
/// the start, `cells_theta` orientations.
GridResult grid_flood_fill(const PoseChecker& checker, int cells_xy, int cells_theta);

}  // namespace cagecheck::bench
