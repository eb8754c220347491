// The graph of free components across neighbouring arcs, one per model (docs/theory.md, "The
// graph, and the two proofs"): nodes are the components of every arc's slice, joined when two of
// neighbouring arcs share a point. The outer graph proves cages, the inner graph escapes.
#pragma once

#include "closure/arc_slices.hpp"

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace cagecheck::detail {

/// A point shared by a component of arc `a` and one of arc `b` (a < b).
struct ArcLink {
  std::size_t from_component;
  std::size_t to_component;
  KPoint point;
};

/// A component of an arc's slice.
struct ArcNode {
  std::size_t arc;
  std::size_t component;
};

/// A breadth-first search of one model's graph from the start's component.
struct ArcSearch {
  ArcModel model = ArcModel::Outer;
  std::vector<ArcNode> nodes;
  std::vector<long> parent;
  std::vector<KPoint> via;  ///< the point shared with the parent (the start: the start point)
  long escaping_node = -1;  ///< the first node found that is unbounded or reaches the threshold
  bool start_found = false;

  /// The arcs (not the start slice) of the nodes reached.
  std::set<std::size_t> arcs() const;
};

/// The proof machinery contradicting itself (a link that cannot be located, a finer outer graph
/// that proves less than a coarser one, an inner graph that leaves a proven cage): a bug, which
/// must end the run as an internal error (the CLI's exit 70), never with a verdict
/// (docs/theory.md, "When the proof contradicts itself").
class ProofInconsistency : public std::logic_error {
 public:
  explicit ProofInconsistency(const std::string& what)
      : std::logic_error("internal error: " + what + " (please report this scene)") {}
};

/// Where a point lies among one slice's components (CoverArrangement::component_at).
using ComponentLookup = std::function<std::optional<std::size_t>(const KPoint&)>;

/// The links that the points shared by two slices' overlay make (`points`: one per pair of
/// intersecting overlay components), each overlay component mapped to its slice's component at
/// the first of its points that `in_a` (`in_b`) locates. A shared point is free in both slices,
/// so it always lies in a component of each; when a lookup fails all the same, an inner model
/// (`outer` false) skips that point, as a missed link there only hides an escape, and an outer
/// model throws ProofInconsistency: a missed link there could hide a path out of a cage.
std::vector<ArcLink> overlay_links(const std::vector<SharedPoint>& points,
                                   const ComponentLookup& in_a, const ComponentLookup& in_b,
                                   bool outer);

/// Throws ProofInconsistency unless `finer`, an outer search after arcs of a proven cage were
/// split, still proves it: finer arcs have smaller outer sets, so it cannot fail but by a bug.
void require_still_caged(const ArcSearch& finer);
/// Throws ProofInconsistency when `inner`, the inner graph's search within a proven cage,
/// reaches an escaping component (an escape proof against the cage's proof).
void require_inside_cage(const ArcSearch& inner);

class ArcGraph {
 public:
  /// `through_hulls`: link the outer models' slices through the hulls of each robot's two
  /// C-obstacles where the scene allows it (hull_links.hpp), else by their overlay.
  /// `drop_settled`: a slice gives up its arrangement, keeping its summaries, as soon as its
  /// links to both neighbouring arcs are known: only a split beside it needs it again
  /// (docs/theory.md, "Order": memory), so a search holds the arrangements of its frontier
  /// only. An escape's witness rebuilds those of the arcs on its path (measured: no cost that
  /// shows on the regression escapes). The start slice and the two arcs beside it keep theirs:
  /// every search looks the start up there.
  ArcGraph(const ArcPartition& partition, ArcSlices& slices, const Deadline& deadline,
           bool through_hulls = true, bool drop_settled = false)
      : partition_(partition),
        slices_(slices),
        deadline_(deadline),
        through_hulls_(through_hulls),
        drop_settled_(drop_settled) {}

  /// How far a search goes: to the first escaping node, or through everything reachable.
  enum class Extent { FirstEscape, Everything };

  /// Called once by a search when it has made `after` links (docs/theory.md, "Links on several
  /// processes": the verifier then makes the rest on several processes). It may make links.
  struct FarHook {
    std::size_t after = 0;
    std::function<void()> then;
  };

  /// The search of `model`'s graph from `start` (for the outer and window models, an isolated
  /// free start at theta = 0 is looked for in the two arcs that hold theta = 0).
  ArcSearch search(ArcModel model, const KPoint& start, Extent extent,
                   const FarHook* far = nullptr);

  /// The links between components of neighbouring arcs `a` < `b` under `model` (made on first
  /// need, then kept).
  const std::vector<ArcLink>& links(std::size_t a, std::size_t b, ArcModel model);

  /// Forgets the links that name an arc of `arcs` (split, gone, or rebuilt with other disc
  /// polygons).
  void forget(const std::set<std::size_t>& arcs);

  /// Every pair of neighbouring arcs (a < b, the start slice with the two arcs beside it
  /// included) whose links under `model` are not made yet, in the partition's order: what a
  /// search over the whole graph would make.
  std::vector<std::pair<std::size_t, std::size_t>> unmade_links(ArcModel model) const;
  /// Links of `a` < `b` under `model` made elsewhere (another process, from the same slices:
  /// forked_links.hpp), kept as if made here.
  void adopt_links(std::size_t a, std::size_t b, ArcModel model, std::vector<ArcLink> links);

  /// Where the outer graph leaks (docs/theory.md, "Order"), from a search of `Extent::
  /// Everything`: the arcs where no bounded component is reached (the start's region is merged
  /// with an escaping one there), and the two arcs of every link from a bounded reached component
  /// to an escaping one; each with its neighbours.
  std::set<std::size_t> leak_arcs(const ArcSearch& outer);
  /// Where neither proof holds and an escape may pass: when some reached outer component
  /// escapes, every arc the search reached, with its neighbours (the inner graph needs the whole
  /// way fine, and with a threshold the way to the escaping components may cross arcs whose
  /// reached components are all bounded); nothing when none escapes.
  std::set<std::size_t> arcs_to_split(const ArcSearch& outer);
  /// The arcs where the outer graph's start component escapes (the start slice stands for its
  /// neighbours): where a motion may exist that no proof has settled.
  std::set<std::size_t> escaping_arcs(const ArcSearch& outer);

 private:
  void add_with_neighbours(std::size_t arc, std::set<std::size_t>& out) const;
  bool escaping(const ArcNode& n);  ///< under the outer model
  /// Drops `arc`'s arrangement under `model` if its links to both neighbours are known (not for
  /// the start slice and the arcs beside it).
  void drop_if_settled(std::size_t arc, ArcModel model);

  const ArcPartition& partition_;
  ArcSlices& slices_;
  const Deadline& deadline_;
  bool through_hulls_;
  bool drop_settled_;
  using LinkKey = std::tuple<std::size_t, std::size_t, ArcModel>;
  const std::vector<ArcLink>& settled(const LinkKey& key, std::vector<ArcLink> links);
  std::map<LinkKey, std::vector<ArcLink>> links_;
  std::size_t made_ = 0;  // links made here (not adopted) so far
};

}  // namespace cagecheck::detail
