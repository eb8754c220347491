// Each verify of a run starts from the last proven cage's arcs of the same object
// (docs/theory.md, "Starting from earlier arcs": any arcs halved from the first partition give
// the same proofs; only where the work begins changes).
#include <cagecheck/closure/incremental_verifier.hpp>

#include <algorithm>

namespace cagecheck {

StartArcs StartArcs::of(const VerifyReport& report) {
  StartArcs s;
  if (report.arcs == 0) return s;  // no arc graph (an escape found before it)
  s.arcs.reserve(report.arc_spans.size());
  for (const ArcSpan& a : report.arc_spans) s.arcs.emplace_back(a.lo, a.hi);
  s.disc_vertices = report.disc_vertices;
  return s;
}

VerifyOptions StartArcs::applied_to(VerifyOptions options) const {
  if (arcs.empty()) return options;
  options.start_arcs = arcs;
  options.disc_vertices = std::clamp(disc_vertices, options.disc_vertices,
                                     std::max(options.disc_vertices, options.max_disc_vertices));
  return options;
}

StartArcs coarser_arcs(const StartArcs& cage, const StartArcs& escape) {
  if (escape.arcs.empty()) return cage;
  if (cage.arcs.empty()) return {};
  std::vector<std::pair<double, double>> all = cage.arcs;
  all.insert(all.end(), escape.arcs.begin(), escape.arcs.end());
  // By low end, the wider first among those with the same low end; an arc inside the last one
  // kept is dropped. (Arcs from other options, neither nested nor apart, only guide where the
  // splitting stops: any start arcs are sound.)
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : x.second > y.second;
  });
  StartArcs out;
  for (const auto& arc : all) {
    if (!out.arcs.empty() && arc.second <= out.arcs.back().second) continue;
    out.arcs.push_back(arc);
  }
  out.disc_vertices = std::min(cage.disc_vertices, escape.disc_vertices);
  return out;
}

IncrementalVerifier::IncrementalVerifier(VerifyOptions options) : options_(std::move(options)) {}

VerifyReport IncrementalVerifier::verify(const Scene& scene) {
  return verify(scene, options_);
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
  if (o.mode == VerifyMode::Certified && same_object(last_cage_, scene)) {
    const StartArcs start = same_object(last_escape_, scene)
                                ? coarser_arcs(last_cage_->arcs, last_escape_->arcs)
                                : last_cage_->arcs;
    o = start.applied_to(std::move(o));
    ++started_from_earlier_arcs_;
  }
  const VerifyReport report = cagecheck::verify(scene, o);
  StartArcs arcs = StartArcs::of(report);
  if (arcs.arcs.empty()) return report;
  if (proves_closure(report.verdict))
    last_cage_ = DecidedArcs{scene.object, scene.reference, std::move(arcs)};
  else if (report.verdict == Verdict::Escapes)
    last_escape_ = DecidedArcs{scene.object, scene.reference, std::move(arcs)};
  return report;
}

}  // namespace cagecheck
