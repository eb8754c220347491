// The arrangement of the boundaries of open regions, with each face's cover count and the free
// cells and their connectivity (DESIGN.md section 3). Touching is free: an edge or vertex lying
// on region boundaries but inside none is free even when every face around it is covered, and
// connectivity follows it.
#pragma once

#include "cgal_kernel.hpp"
#include "convex_pieces.hpp"

#include <cagecheck/slice.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace cagecheck::detail {

/// A boundary segment of one or more open regions. `left` (`right`) counts the regions that have
/// this segment on their boundary with their interior to the left (right) of source -> target.
/// A region's slit (a free segment with the region on both sides) has left = right = 1.
struct BoundarySegment {
  KPoint source;
  KPoint target;
  int left = 0;
  int right = 0;
};

/// Appends the edges of a convex counter-clockwise piece (interior to the left of each edge).
void append_piece_boundary(const ConvexPiece& piece, std::vector<BoundarySegment>& out);

/// Translates segments by a vector.
std::vector<BoundarySegment> translated(const std::vector<BoundarySegment>& segments,
                                        const KVector& by);

class CoverArrangement {
 public:
  /// Builds the arrangement of the segments (one sweep) and labels every cell. Throws
  /// std::logic_error if the labels are inconsistent (the input is not a set of region boundaries).
  explicit CoverArrangement(const std::vector<BoundarySegment>& segments);
  ~CoverArrangement();
  CoverArrangement(CoverArrangement&&) noexcept;
  CoverArrangement& operator=(CoverArrangement&&) noexcept;

  /// The boundary of the union of the regions, slits included, as segments with left/right in
  /// {0, 1}: the union treated as one open region.
  std::vector<BoundarySegment> union_boundary() const;

  /// The free component of `start`. `start_free_exactly` is the exact answer to "is the start
  /// outside every region's interior", used when the start is an isolated free point.
  /// `threshold_squared`: escape distance squared; empty for infinity.
  FreeComponent component_of(const KPoint& start, bool start_free_exactly,
                             const std::optional<FT>& threshold_squared) const;

  std::size_t vertices() const;
  std::size_t edges() const;
  std::size_t faces() const;
  /// Components of the free set that contain a free face or a free edge.
  std::size_t free_components() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagecheck::detail
