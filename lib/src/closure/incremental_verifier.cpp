// Each verify of a run starts from the last proven cage's arcs of the same object
// (docs/theory.md, "Starting from earlier arcs": any arcs halved from the first partition give
// the same proofs; only where the work begins changes).
#include <cagecheck/closure/incremental_verifier.hpp>

#include "closure/retraced_escape.hpp"

#include <cagecheck/witness/witness_validator.hpp>

#include <algorithm>
#include <chrono>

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

// `scene`'s object is `object` at the file's pose, about `reference`.
static bool same_object_at(const PolygonWithHoles& object, const Point2& reference,
                           const Scene& scene) {
  return object.outer == scene.object.outer && object.holes == scene.object.holes &&
         reference == scene.reference;
}

// The arcs are the object's: its radius about the reference point sets every arc's epsilon, and
// its symmetry the period they cover. Robots, obstacles, threshold and ceiling may differ.
bool IncrementalVerifier::same_object(const std::optional<DecidedArcs>& arcs, const Scene& scene) {
  return arcs && same_object_at(arcs->object, arcs->reference, scene);
}

// A witness is checked by the same validator that passes every escape verify reports
// (docs/theory.md, "Earlier escapes"); it knows nothing of a ceiling (energy's probes), so under
// one it is held under it first. A scene that overlaps the object at its pose gets verify's own
// answer.
std::optional<VerifyReport> IncrementalVerifier::reused_escape(const Scene& scene,
                                                               const VerifyOptions& options) {
  if (options.mode != VerifyMode::Certified || escapes_.empty()) return std::nullopt;
  const auto started = std::chrono::steady_clock::now();
  const std::optional<Rational> threshold = threshold_in_force(scene, options);
  std::optional<WitnessValidator> validator;
  const detail::Deadline deadline(started, options.time_limit, options.stop);
  bool newest = true;  // only the newest escape of this object is followed again (the others
                       // as found): a push that fails costs a few milliseconds
  for (auto e = escapes_.rbegin(); e != escapes_.rend(); ++e) {
    if (!same_object_at(e->object, e->reference, scene) || e->threshold != threshold) continue;
    if (!validator) {
      if (!invalid_scene_elements(scene).empty()) return std::nullopt;
      validator.emplace(scene, threshold);
    }
    std::optional<EscapeWitness> w =
        detail::followed_escape(scene, *validator, e->witness, newest, options.ceiling, deadline);
    newest = false;
    if (!w) continue;
    VerifyReport r;
    r.scene_name = scene.name;
    r.verdict = Verdict::Escapes;
    r.mode = VerifyMode::Certified;
    r.reference = scene.reference;
    r.threshold = threshold;
    r.reason = "found without any slice: an earlier verify's escape, validated for this scene";
    r.witness = std::move(w);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    // The newest (as followed in this scene): the next probe is likeliest to be let out by the
    // same path.
    escapes_.erase(std::next(e).base());
    keep_escape(scene, options, *r.witness);
    return r;
  }
  return std::nullopt;
}

void IncrementalVerifier::keep_escape(const Scene& scene, const VerifyOptions& options,
                                      const EscapeWitness& w) {
  escapes_.push_back(
      FoundEscape{scene.object, scene.reference, threshold_in_force(scene, options), w});
  if (escapes_.size() > kKeptEscapes) escapes_.erase(escapes_.begin());
}

std::optional<VerifyReport> IncrementalVerifier::earlier_escape(const Scene& scene) {
  std::optional<VerifyReport> reused = reused_escape(scene, options_);
  if (reused) {
    ++verifies_;
    ++earlier_escapes_reused_;
  }
  return reused;
}

VerifyReport IncrementalVerifier::verify(const Scene& scene, const VerifyOptions& options) {
  ++verifies_;
  if (std::optional<VerifyReport> reused = reused_escape(scene, options)) {
    ++earlier_escapes_reused_;
    return *reused;
  }
  VerifyOptions o = options;
  if (o.mode == VerifyMode::Certified && same_object(last_cage_, scene)) {
    const StartArcs start = same_object(last_escape_, scene)
                                ? coarser_arcs(last_cage_->arcs, last_escape_->arcs)
                                : last_cage_->arcs;
    o = start.applied_to(std::move(o));
    ++started_from_earlier_arcs_;
  }
  const VerifyReport report = cagecheck::verify(scene, o);
  if (report.verdict == Verdict::Escapes && report.witness && o.mode == VerifyMode::Certified)
    keep_escape(scene, o, *report.witness);
  StartArcs arcs = StartArcs::of(report);
  if (arcs.arcs.empty()) return report;
  if (proves_closure(report.verdict))
    last_cage_ = DecidedArcs{scene.object, scene.reference, std::move(arcs)};
  else if (report.verdict == Verdict::Escapes)
    last_escape_ = DecidedArcs{scene.object, scene.reference, std::move(arcs)};
  return report;
}

}  // namespace cagecheck
