// The slices of every arc under the verifier's models (docs/theory.md, "Over every orientation"
// and "Cage window"), built on first use. Their components' summaries are kept until the arc is
// split or the disc polygons are refined; their arrangements may be dropped earlier, once the arc
// is settled (docs/theory.md, "Order": memory), and are rebuilt, identically, if needed again.
// The deadline keeps room for freeing what is kept.
#pragma once

#include "closure/arc_partition.hpp"
#include "slice/cover_arrangement.hpp"
#include "slice/deadline.hpp"
#include "slice/slice_builder.hpp"
#include "slice/window_clip.hpp"

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <vector>

namespace cagecheck::detail {

/// Outer: robots shrunk by the arc's epsilon (inscribed polygons), obstacles eroded: a superset
/// of the free set at every angle of the arc. Inner: robots grown (circumscribed), obstacles
/// dilated: a subset. Window: the outer model with C-obstacles clipped to a box about the start.
/// InnerWindow: the inner model within that box (a covered frame around it, the unbounded
/// outside beyond), for the lower bounds of a cage the window proved: the inner graph's reach is
/// inside the outer one's, hence inside the box, where the two inner models agree.
enum class ArcModel { Outer, Inner, Window, InnerWindow };

/// The inner models (subsets of the free set): Inner and InnerWindow.
inline bool is_inner(ArcModel m) {
  return m == ArcModel::Inner || m == ArcModel::InnerWindow;
}

/// What the graph's searches and the bounds read of a slice: its components (numbered as its
/// arrangement numbers them) measured from the start, without their areas (which would keep
/// the arrangement's points alive). Small; kept while the arc lives.
struct SliceSummary {
  std::vector<ComponentSummary> components;
  /// Per component: unbounded, or a point farther than the threshold from the start.
  std::vector<char> escaping;
};

/// One slice under one model: its arrangement and what the links between slices read.
struct ArcSlice {
  ArcSlice(const std::vector<BoundarySegment>& segments, const Deadline& deadline)
      : arrangement(segments, deadline) {}
  CoverArrangement arrangement;
  std::vector<BoundarySegment> boundary;
  /// Outer models of a scene whose C-obstacles are its robots' alone, each convex
  /// (SliceBuilder::robots_alone_convex): where each robot's C-obstacle lies, for the links
  /// through hulls (hull_links.hpp). Empty otherwise.
  std::optional<std::vector<RobotFootprint>> footprints;
  /// The window the model clips to, if any.
  std::optional<Window> window;
};

class ArcSlices {
 public:
  ArcSlices(const Scene& scene, const SliceBuilder& builder, const ArcPartition& partition,
            const KPoint& start, const std::optional<FT>& threshold_squared, Deadline& deadline,
            int disc_vertices);

  /// Arc `arc`'s slice under `model`, built if needed (rebuilt if dropped: the same segments
  /// give the same arrangement and component numbers, checked against the kept summary).
  const ArcSlice& slice(std::size_t arc, ArcModel model);
  /// Its components' summaries: kept, or from the slice built now.
  const SliceSummary& summary(std::size_t arc, ArcModel model);
  /// Whether the slice's summary is known (its arrangement may be gone).
  bool summarized(std::size_t arc, ArcModel model) const;
  /// A summary made elsewhere (another process, from the same segments: forked_links.hpp), kept
  /// as if this slice had been built and dropped; a later build is checked against it. Throws
  /// std::logic_error when one is kept already and differs.
  void adopt_summary(std::size_t arc, ArcModel model, SliceSummary summary);
  /// Whether the slice's arrangement is held now.
  bool holds(std::size_t arc, ArcModel model) const;
  /// Frees the slice's arrangement and keeps its summary (a settled arc).
  void drop_geometry(std::size_t arc, ArcModel model);
  /// Frees every slice of `arc` with its summaries (an arc split is gone).
  void release(std::size_t arc);
  /// How many dropped arrangements were built again.
  std::size_t rebuilt() const { return rebuilt_; }

  int disc_vertices() const { return disc_vertices_; }
  /// Doubles the disc polygons' corners. Returns the arcs whose slices this changes (those that
  /// used the old count: an arc with a large epsilon uses fewer corners and keeps its slices),
  /// freed now and rebuilt on their next use.
  std::set<std::size_t> double_disc_vertices();
  /// The largest robot radius (for the disc polygons' error).
  double max_radius() const { return max_radius_; }
  /// The box of the Window model (set before its first slice).
  void set_window(const std::optional<Window>& window) { window_ = window; }

 private:
  static constexpr std::size_t kModels = 4;
  struct Stored {
    std::array<int, kModels> corners{};  ///< of the slice kept under each model
    std::array<std::unique_ptr<ArcSlice>, kModels> slice;
    std::array<std::optional<SliceSummary>, kModels> summary;
  };
  int corners_for(const Arc& arc, ArcModel model) const;
  void free_slice(std::unique_ptr<ArcSlice>& s);
  static double cells(const ArcSlice& s);

  const SliceBuilder& builder_;
  const ArcPartition& partition_;
  KPoint start_;
  std::optional<FT> threshold_squared_;
  Deadline& deadline_;
  int disc_vertices_;
  double max_radius_ = 0;
  std::optional<Window> window_;
  std::deque<Stored> stored_;  // a deque: summaries handed out stay put when it grows
  std::size_t rebuilt_ = 0;
  // Freeing the kept arrangements after a stop takes time too (a third of a second for 200,000
  // vertices): the deadline keeps room for it, from their size and the rate measured whenever
  // slices are freed during refinement.
  double alive_cells_ = 0;
  double teardown_seconds_per_cell_ = kFirstSecondsPerCell;
};

}  // namespace cagecheck::detail
