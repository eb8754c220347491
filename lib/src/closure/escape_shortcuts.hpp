// The escapes tried before any arc graph (docs/theory.md, "Straight slides" and "Turn, then
// slide"): plans made in floating point, each candidate a witness that the validator checks
// exactly. They decide nothing on their own; they only find easy escapes sooner.
#pragma once

#include "closure/escape_planner.hpp"
#include "closure/turn_plan.hpp"
#include "closure/witness_building.hpp"

#include <functional>
#include <optional>

namespace cagecheck::detail {

class EscapeShortcuts {
 public:
  /// `reach`: escape_reach of the scene; `straight_slides`, `sampled_escapes`: the
  /// VerifyOptions of those names.
  EscapeShortcuts(const Scene& scene, const SliceBuilder& builder, LazyWitnessValidator& validator,
                  const Deadline& deadline, const Rational& reach,
                  const std::optional<FT>& threshold_squared, bool straight_slides,
                  bool sampled_escapes);

  /// The object slides straight out at its start orientation (one translation leg to beyond
  /// the escape reach). For cages this costs the plan and a few translation tests.
  std::optional<EscapeWitness> straight_slide();

  /// The object turns in place at its start to one planned orientation, then slides straight
  /// out or out through the exact slice there (inner model, `disc_vertices` corners). The
  /// slice step is skipped when `start_slice_decides()` (the start slice's inner component
  /// already escapes, or holds no start), asked only when the slides found nothing.
  std::optional<EscapeWitness> turn_then_slide(int disc_vertices,
                                               const std::function<bool()>& start_slice_decides);

  /// The sampling planner (escape_planner.hpp) grown by up to `evaluations` more clearance
  /// evaluations, from where its last call stopped; its path, once found, as witness legs that
  /// the validator accepts. Nothing when `sampled_escapes` is off, the start has no room for the
  /// planner's margin, or the witness fails (then the planner is not asked again).
  std::optional<EscapeWitness> sampled_escape(std::int64_t evaluations);

  /// The object turns a full circle in place at its start, in steps sized by the planner's
  /// clearances: a path (no escape) that the validator accepts, or nothing. A cage's bounds use
  /// it as proof that every orientation is reachable (docs/theory.md, "Bounds of a cage").
  std::optional<EscapeWitness> full_turn();

 private:
  EscapePlanner& planner();
  std::optional<EscapeWitness> slid_out(const EscapeWitness& prefix);
  std::optional<EscapeWitness> out_through_slice(EscapeWitness turned, int disc_vertices);
  EscapeWitness turn_in_place(const TurnPlan& plan) const;

  const Scene& scene_;
  const SliceBuilder& builder_;
  LazyWitnessValidator& validator_;
  const Deadline& deadline_;
  Rational reach_;
  std::optional<FT> threshold_squared_;
  bool straight_slides_;
  bool sampled_escapes_;
  KPoint start_;
  std::optional<EscapePlanner> planner_;  // made on first use, grown across calls
  int planner_calls_ = 0;
};

}  // namespace cagecheck::detail
