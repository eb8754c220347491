// Curved outlines decided through polygons on both sides of them (docs/theory.md, "Curved
// outlines"): the inner scene's free space holds the curved scene's, the outer scene's lies in it.
#include <cagecheck/closure/curved_verify.hpp>

#include <cagecheck/closure/incremental_verifier.hpp>
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include "closure/bounds_tightening.hpp"
#include "closure/proven_motions.hpp"

#include <chrono>
#include <sstream>

namespace cagecheck {
namespace {

// A cage of the inner polygons bounds the curves' motion from above (their free space holds the
// curves'), but its lower bounds are motions of the inner polygons, which the curves may not
// make. The outer polygons' motions are the curves' own, so the lower bounds are what the outer
// polygons' inner graph reaches at the inner proof's final arcs, in its window (docs/theory.md,
// "Curved outlines": bounds) — no second cage proof: the inner one bounds them from above. At a
// tolerance of 1 (the proof's bounds, nothing after it) only their start slice.
void bound_curves_from_below(VerifyReport& inner, const Scene& outer_scene,
                             const VerifyOptions& options, double seconds_left) {
  if (!inner.cage) return;
  CageBounds& c = *inner.cage;
  VerifyOptions o = StartArcs::of(inner).applied_to(options);
  o.time_limit = std::max(0.001, seconds_left);
  const detail::MotionSearch search{options.bounds_tolerance < 1, c.window, c.full_turn};
  const detail::ProvenMotions outer = detail::proven_motions(outer_scene, o, search);
  const bool bounded = outer.bounds.has_value();
  c.max_displacement_lower =
      bounded ? std::min(outer.bounds->max_displacement_lower, c.max_displacement_upper) : 0.0;
  c.orientations_lower = bounded ? outer.bounds->orientations_lower : std::nullopt;
  if (!c.bounds_gap) return;
  c.bounds_gap = detail::bounds_gap(c);
  if (*c.bounds_gap > options.bounds_tolerance)
    c.bounds_note =
        bounded ? "the curves' lower bounds are the outer polygons' motions, "
                  "reached at the inner polygons' arcs"
                : "no lower bound for the curves: for the outer polygons " + outer.none_because;
}

std::size_t vertices(const PolygonWithHoles& p) {
  std::size_t n = p.outer.size();
  for (const Ring& h : p.holes) n += h.size();
  return n;
}

// Neither scene decides: undecided, with both answers, and where the inner polygons escape and
// the outer ones do not, the curves are within the tolerance of deciding.
VerifyReport disagreement(const VerifyReport& inner, const VerifyReport& outer,
                          const Rational& tol) {
  std::ostringstream why;
  why << "the inner polygons give " << verdict_name(inner.verdict);
  if (!inner.reason.empty()) why << " (" << inner.reason << ")";
  why << ", the outer ones " << verdict_name(outer.verdict);
  if (!outer.reason.empty()) why << " (" << outer.reason << ")";
  if (inner.verdict == Verdict::Escapes && outer.verdict != Verdict::Undecided)
    why << ": the curves are within the flattening tolerance " << to_double(tol)
        << " of deciding; try a finer --flatten-tolerance";
  VerifyReport undecided = inner;
  undecided.verdict = Verdict::Undecided;
  undecided.reason = why.str();
  undecided.witness.reset();
  undecided.cage.reset();
  undecided.penetrations.clear();
  return undecided;
}

}  // namespace

VerifyReport verify_curved(const CurvedScene& scene, const VerifyOptions& options,
                           const std::optional<Rational>& tolerance) {
  if (!scene.has_curves()) return verify(scene.scene, options);
  const auto started = std::chrono::steady_clock::now();
  const Rational tol = tolerance.value_or(default_flatten_tolerance(scene));
  const std::optional<Rational> threshold = threshold_in_force(scene.scene, options);
  const auto flat = flatten(scene, tol);
  if (const auto* p = std::get_if<FlattenProblem>(&flat)) {
    VerifyReport report;
    report.scene_name = scene.scene.name;
    report.reference = scene.scene.reference;
    report.threshold = threshold;
    report.reason = p->element + ": " + p->message + " (at flattening tolerance " +
                    std::to_string(to_double(tol)) + ")";
    report.flattening = FlatteningUse{tol, "", Verdict::Undecided, std::nullopt, 0, 0, 0};
    return report;
  }
  const FlattenedScene& f = std::get<FlattenedScene>(flat);
  FlatteningUse use{tol,
                    "inner",
                    Verdict::Undecided,
                    std::nullopt,
                    f.pieces,
                    vertices(f.inner.object),
                    vertices(f.outer.object)};
  VerifyReport inner = verify(f.inner, options);
  use.inner = inner.verdict;
  const auto finish = [&](VerifyReport r) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    r.flattening = use;
    return r;
  };
  // A cage of the inner polygons is one of the curves; so is their overlap at the pose.
  if (proves_closure(inner.verdict)) {
    bound_curves_from_below(
        inner, f.outer, options,
        options.time_limit -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    return finish(inner);
  }
  if (inner.verdict == Verdict::Invalid) return finish(inner);
  // An escape of the inner polygons that keeps clear of the outer ones too, as the independent
  // validator decides exactly, is an escape of the curves: no second verify.
  if (inner.verdict == Verdict::Escapes && inner.witness &&
      validate_witness(f.outer, *inner.witness, threshold).valid) {
    use.carried_by = "outer";
    use.outer = Verdict::Escapes;
    return finish(inner);
  }
  // From the inner verify's final arcs: the proofs do not depend on how the arcs came about
  // (docs/theory.md, "Starting from earlier arcs"), and the two scenes differ only within the
  // tolerance, so the outer one skips the coarse rounds the inner one has been through.
  VerifyOptions rest = StartArcs::of(inner).applied_to(options);
  rest.time_limit = std::max(
      0.0, options.time_limit -
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  VerifyReport outer = verify(f.outer, rest);
  use.outer = outer.verdict;
  if (outer.verdict == Verdict::Escapes) {
    use.carried_by = "outer";
    return finish(outer);
  }
  use.carried_by.clear();
  return finish(disagreement(inner, outer, tol));
}

}  // namespace cagecheck
