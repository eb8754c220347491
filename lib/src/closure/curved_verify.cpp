// Curved outlines decided through polygons on both sides of them (docs/theory.md, "Curved
// outlines"): the inner scene's free space holds the curved scene's, the outer scene's lies in it.
#include <cagecheck/closure/curved_verify.hpp>

#include <cagecheck/closure/incremental_verifier.hpp>
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <chrono>
#include <sstream>

namespace cagecheck {
namespace {

std::size_t vertices(const PolygonWithHoles& p) {
  std::size_t n = p.outer.size();
  for (const Ring& h : p.holes) n += h.size();
  return n;
}

}  // namespace

VerifyReport verify_curved(const CurvedScene& scene, const VerifyOptions& options,
                           const std::optional<Rational>& tolerance) {
  if (!scene.has_curves()) return verify(scene.scene, options);
  const auto started = std::chrono::steady_clock::now();
  const Rational tol = tolerance.value_or(default_flatten_tolerance(scene));
  const std::optional<Rational> threshold =
      options.threshold ? options.threshold->distance : scene.scene.threshold;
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
  if (proves_closure(inner.verdict) || inner.verdict == Verdict::Invalid) return finish(inner);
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
  return finish(undecided);
}

}  // namespace cagecheck
