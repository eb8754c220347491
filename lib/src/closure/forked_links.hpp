// One verify on several processes (docs/theory.md, "Links on several processes"): the links of
// one model's graph, and the slices they are made from, computed by forked copies of the
// verifier, each for a run of neighbouring arcs, and sent back exactly. The library is built
// without CGAL's thread support (its lazy numbers are not thread-safe), so the work is split
// between processes, not threads; a copy shares every byte of the verifier's state at the fork,
// so what it sends back is what this process would have made itself.
#pragma once

#include "closure/arc_graph.hpp"

namespace cagecheck::detail {

/// Fewer unmade links than this are made here alone: a fork costs more than a few slices.
inline constexpr std::size_t kForkedLinksMinimum = 8;

/// What a run of links made elsewhere brings back: the summaries of the slices it built and
/// its links, exact (serialized as text: rationals in base 16).
struct LinkBatch {
  ArcModel model = ArcModel::Outer;
  std::vector<std::pair<std::size_t, SliceSummary>> summaries;
  std::vector<std::tuple<std::size_t, std::size_t, std::vector<ArcLink>>> links;
};

/// The batch as text, and back; `parse_link_batch` returns nothing for text it cannot read in
/// full (a copy that died mid-way).
std::string link_batch_text(const LinkBatch& batch);
std::optional<LinkBatch> parse_link_batch(const std::string& text);

/// Makes the links `graph.unmade_links(model)` names on `jobs` processes: this one and
/// `jobs - 1` forked copies, each taking a run of the pairs in the partition's order, the copies
/// sending back their slices' summaries and links, which `graph` and `slices` then keep as
/// their own (adopt_summary, adopt_links). A copy that ends by the deadline ends this call by it
/// (TimeLimitReached); one that fails otherwise, or dies, has its pairs made here, where the
/// same failure then shows as it would with one process. Does nothing for `jobs` < 2 or fewer
/// than kForkedLinksMinimum pairs.
void make_links_forked(ArcGraph& graph, ArcSlices& slices, ArcModel model, int jobs,
                       const Deadline& deadline);

}  // namespace cagecheck::detail
