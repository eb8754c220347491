// C-obstacles of robots and obstacles at one exact orientation (docs/theory.md, "Configuration
// space and slices"): robot i: c_i + (-R A) + D(r_i), obstacle j: O_j + (-R A), with A in its body
// frame.
#pragma once

#include "geometry/convex_pieces.hpp"
#include "slice/cover_arrangement.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <vector>

namespace cagecheck::detail {

/// -R t for each body-frame triangle t: the pieces of -R A. The point reflection keeps
/// counter-clockwise orientation.
std::vector<ConvexPiece> reflected_rotated(const std::vector<Ring>& body_triangles,
                                           const ExactRotation& rotation);

/// Boundary (slits included) of the union of open convex pieces (none: nothing).
std::vector<BoundarySegment> union_of_pieces(const std::vector<ConvexPiece>& pieces,
                                             const Deadline& deadline = {});

/// Boundary (slits included) of the union of open regions, each given by its labelled boundary
/// (as union_of_pieces and CoverArrangement::union_boundary give them; a region with holes too).
std::vector<BoundarySegment> union_of_regions(
    const std::vector<std::vector<BoundarySegment>>& regions, const Deadline& deadline = {});

/// Appends the convex sums t + b of every obstacle triangle t and body piece b (the pieces of
/// O + (-R A)).
void append_obstacle_sums(const std::vector<Ring>& obstacle_triangles,
                          const std::vector<ConvexPiece>& reflected_body,
                          std::vector<ConvexPiece>& out, const Deadline& deadline = {});

/// Boundary of the open C-obstacle int(O + (-R A)) of an obstacle tiled by `obstacle_triangles`.
std::vector<BoundarySegment> obstacle_shape_boundary(const std::vector<Ring>& obstacle_triangles,
                                                     const std::vector<ConvexPiece>& reflected_body,
                                                     const Deadline& deadline = {});

}  // namespace cagecheck::detail
