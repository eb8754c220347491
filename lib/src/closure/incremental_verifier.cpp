// Each verify of a run starts from the last proven cage's arcs of the same object
// (docs/theory.md, "Starting from earlier arcs": any arcs halved from the first partition give
// the same proofs; only where the work begins changes).
#include <cagecheck/closure/incremental_verifier.hpp>

#include <algorithm>

namespace cagecheck {
namespace {

// The coarser of two partitions of one period at each orientation. Both are halvings of the same
// first arcs, so any two of their arcs are nested or apart: the arcs contained in no other arc
// of either partition. (Arcs from other options, neither nested nor apart, only guide where the
// splitting stops: any start arcs are sound.)
std::vector<std::pair<double, double>> coarser_of(std::vector<std::pair<double, double>> a,
                                                  const std::vector<std::pair<double, double>>& b) {
  a.insert(a.end(), b.begin(), b.end());
  // By low end, and the wider first among those with the same low end.
  std::sort(a.begin(), a.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : x.second > y.second;
  });
  std::vector<std::pair<double, double>> out;
  for (const auto& arc : a) {
    if (!out.empty() && arc.second <= out.back().second) continue;  // inside the last kept
    out.push_back(arc);
  }
  return out;
}

}  // namespace

IncrementalVerifier::IncrementalVerifier(VerifyOptions options) : options_(std::move(options)) {}

VerifyReport IncrementalVerifier::verify(const Scene& scene) {
  return verify(scene, options_);
}

IncrementalVerifier::DecidedArcs IncrementalVerifier::decided_arcs(const Scene& scene,
                                                                   const VerifyReport& report) {
  DecidedArcs d{scene.object, scene.reference, {}, report.disc_vertices};
  d.arcs.reserve(report.arc_spans.size());
  for (const ArcSpan& a : report.arc_spans) d.arcs.emplace_back(a.lo, a.hi);
  return d;
}

// The arcs are the object's: its radius about the reference point sets every arc's epsilon, and
// its symmetry the period they cover. Robots, obstacles, threshold and ceiling may differ.
bool IncrementalVerifier::same_object(const std::optional<DecidedArcs>& arcs, const Scene& scene) {
  return arcs && arcs->object.outer == scene.object.outer &&
         arcs->object.holes == scene.object.holes && arcs->reference == scene.reference;
}

VerifyReport IncrementalVerifier::verify(const Scene& scene, const VerifyOptions& options) {
  ++verifies_;
  VerifyOptions o = options;
  // A cage near the critical value needs its leaks' narrow arcs again, and an escape near it
  // needs them too; a cage proven far finer than an escape nearby needed (every leak refined
  // down to nothing) would cost the escape more than its own rounds: the coarser of the two.
  if (o.mode == VerifyMode::Certified && same_object(last_cage_, scene)) {
    o.start_arcs = last_cage_->arcs;
    int corners = last_cage_->disc_vertices;
    if (same_object(last_escape_, scene)) {
      o.start_arcs = coarser_of(std::move(o.start_arcs), last_escape_->arcs);
      corners = std::min(corners, last_escape_->disc_vertices);
    }
    o.disc_vertices =
        std::clamp(corners, o.disc_vertices, std::max(o.disc_vertices, o.max_disc_vertices));
    ++started_from_earlier_arcs_;
  }
  VerifyReport report = cagecheck::verify(scene, o);
  if (report.arc_spans.empty() || report.arcs == 0) return report;  // no arc graph
  if (proves_closure(report.verdict)) last_cage_ = decided_arcs(scene, report);
  if (report.verdict == Verdict::Escapes) last_escape_ = decided_arcs(scene, report);
  return report;
}

}  // namespace cagecheck
