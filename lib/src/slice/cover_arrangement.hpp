// The arrangement of the boundaries of open regions, with each face's cover count and the free
// cells and their connectivity (docs/theory.md, "Configuration space and slices"). Touching is
// free: an edge or vertex lying on region boundaries but inside none is free even when every face
// around it is covered, and connectivity follows it.
//
// An arrangement has one or two layers: each segment belongs to one layer, and cover counts,
// free cells and components are kept per layer. Two layers in one sweep give the overlay of two
// free sets, and so the points they share (used to join the slices of neighbouring arcs,
// docs/theory.md, "Over every orientation").
#pragma once

#include "geometry/cgal_kernel.hpp"
#include "geometry/convex_pieces.hpp"
#include "slice/deadline.hpp"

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

/// Summary of one free component (components of positive dimension: free faces and edges).
struct ComponentSummary {
  bool unbounded = false;
  FT area = 0;              ///< exact area (bounded components only; 0 when not asked for)
  FT farthest_squared = 0;  ///< largest squared distance from the centre to a vertex (bounded)
};

/// A point shared by a component of layer 0 and a component of layer 1.
struct SharedPoint {
  std::size_t component0;
  std::size_t component1;
  KPoint point;
};

/// Points through which another slice's components are joined to this one's (ArcGraph's links
/// through hulls, docs/theory.md): a free point of every component of layer 0, and every vertex
/// that may be an isolated free point.
struct LinkPoints {
  std::vector<KPoint> components;  ///< one per component, in no particular order
  std::vector<KPoint> isolated;    ///< a superset of the isolated free points
};

/// A cell of the arrangement (for decompositions of a component into convex pieces).
struct ArrangementEdge {
  KPoint source;
  KPoint target;
  bool free = false;
};

/// A face of the arrangement with its layer-0 label, for drawing: its boundary cycles, each
/// traversed with the face on its left (outer boundary counter-clockwise, holes clockwise; the
/// unbounded face has holes only).
struct ArrangementFace {
  std::vector<std::vector<KPoint>> cycles;
  bool covered = false;
  bool unbounded = false;
  std::optional<std::size_t> component;  ///< layer-0 component of a free face
};

/// A free edge of layer 0 with covered faces on both sides: a slit (touching contact) that a
/// drawing of faces alone would not show.
struct FreeSlit {
  KPoint source;
  KPoint target;
  std::size_t component = 0;
};

class CoverArrangement {
 public:
  /// Builds the arrangement of the segments of both layers in one sweep and labels every cell.
  /// Throws std::logic_error if the labels are inconsistent (the input is not a set of region
  /// boundaries).
  /// The sweep and the labelling check `deadline` as they go (throwing TimeLimitReached).
  explicit CoverArrangement(const std::vector<BoundarySegment>& layer0,
                            const Deadline& deadline = {});
  /// Two layers (either may be empty: a slice with nothing in it).
  CoverArrangement(const std::vector<BoundarySegment>& layer0,
                   const std::vector<BoundarySegment>& layer1, const Deadline& deadline = {});
  ~CoverArrangement();
  CoverArrangement(CoverArrangement&&) noexcept;
  CoverArrangement& operator=(CoverArrangement&&) noexcept;

  /// The boundary of the union of layer 0's regions, slits included, as segments with left/right
  /// in {0, 1}: the union treated as one open region.
  std::vector<BoundarySegment> union_boundary() const;

  /// Number of components of layer 0's free set that contain a free face or a free edge; they
  /// are numbered 0 .. count-1.
  std::size_t component_count() const;
  /// The component holding the unbounded face (layer 0).
  std::size_t unbounded_component() const;
  /// Summaries of layer 0's components, distances measured from `centre`. Without `areas`
  /// every area is left 0: a lazy exact area is a sum over every boundary edge and keeps the
  /// arrangement's points alive as long as it lives (the verifier's summaries outlive their
  /// arrangements, ArcSlices).
  std::vector<ComponentSummary> components(const KPoint& centre, bool areas = true) const;
  /// A vertex of layer-0 component `component` farthest from `centre` (bounded components).
  KPoint farthest_vertex(std::size_t component, const KPoint& centre) const;
  /// The layer-0 component that contains `p`; empty when `p` is covered or an isolated free
  /// point (a vertex with no free edge).
  std::optional<std::size_t> component_at(const KPoint& p) const;

  /// `p` lies in the closure of layer 0's covered region (a covered face, or an edge or vertex
  /// bounding one, or a covered edge).
  bool in_covered_closure(const KPoint& p) const;

  /// Points free in both layers, at least one for each pair of intersecting components (layer
  /// 0's numbering, then layer 1's). Components are closed sets; any two that intersect share a
  /// vertex of the overlay, or are both unbounded (then a point beyond every vertex is given).
  std::vector<SharedPoint> shared_points() const;
  /// Layer 0's link points. A free vertex with no free edge at it has every face at it covered
  /// by regions whose boundary passes through it (a region covering a face there without that
  /// would hold the vertex inside it), so no face there is covered by more regions than pass
  /// through it, and each of those labels at least two of its edges: the vertices with a face
  /// covered more often than half their edges' labels are left out.
  LinkPoints link_points() const;
  /// Number of components of layer 1 (numbering used by shared_points).
  std::size_t component_count_layer1() const;

  /// Every edge with its layer-0 free flag, and every vertex point (for a triangulation).
  std::vector<ArrangementEdge> edges_of_layer0() const;
  std::vector<KPoint> vertex_points() const;
  /// Every face with its boundary and layer-0 label, and every free slit (for pictures).
  std::vector<ArrangementFace> faces_of_layer0() const;
  std::vector<FreeSlit> free_slits_of_layer0() const;

  std::size_t vertices() const;
  std::size_t edges() const;
  std::size_t faces() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void build(const std::vector<BoundarySegment>& layer0, const std::vector<BoundarySegment>& layer1,
             int layers, const Deadline& deadline);
};

}  // namespace cagecheck::detail
