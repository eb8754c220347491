// What `verify` answers and the evidence each answer carries (docs/theory.md, "What the answers
// mean"; the report's keys in docs/cli.md). Below the verifiers: they fill it, the reports
// print it.
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// The answer (docs/cli.md, "Exit codes"): caged 0, escapes 1, invalid 2, undecided 3,
/// immobilized 4. Sampled mode proves nothing between its samples, so its two claims have words
/// of their own: closed-at-samples 5 (the start's component is bounded, or stays within the
/// threshold, at every sample it is tracked through) and open-at-samples 6 (a tracked component
/// escapes at a sample; the links between samples are overlaps, not motions).
enum class Verdict {
  Caged,
  Escapes,
  Invalid,
  Undecided,
  Immobilized,
  ClosedAtSamples,
  OpenAtSamples
};

/// `certified` proves its answers for every orientation; `sampled` is the paper's Proposition 2
/// taken literally (slices every 360/K degrees) and proves nothing between samples.
enum class VerifyMode { Certified, Sampled };

/// One arc of the certified mode's final partition of the circle (radians, relative to the file's
/// pose, in [0, 2 pi]): its sample is `sample`, an exact rotation with an angle near the middle.
struct ArcSpan {
  double lo = 0.0;
  double hi = 0.0;
  ExactRotation sample;
  bool reached = false;  ///< caged: the start's component in the outer graph reaches this arc
  /// undecided at an arc or resolution limit: the outer graph lets the start's component escape
  /// at this arc, and no escape is proven there: the orientations still unresolved
  bool unresolved = false;
};

/// caged and immobilized (and closed-at-samples, where they bound only what the samples saw):
/// the motions from the start that the proof allows.
struct CageBounds {
  /// Reachable orientations, radians relative to the file's pose, rigorous outer bounds: a full
  /// turn, or [orientation_min, orientation_max] (which may be wider than the period of a
  /// symmetric object, never wider than a turn).
  bool full_turn = false;
  double orientation_min = 0.0;
  double orientation_max = 0.0;
  /// The outer bound allows every orientation up to the object's symmetry (a half or quarter turn
  /// maps it onto itself, VerifyReport::symmetry): every placement of its occupied set may be
  /// reached, whether or not the object itself may turn a full circle. Without symmetry it is
  /// `full_turn`.
  bool full_period = false;
  /// Orientations proven reachable (certified mode, when verify tightened its bounds,
  /// VerifyOptions::bounds_tolerance): the object can turn at least to every orientation of
  /// [min, max], or a full circle (then [-pi, pi]); `full_period`: it reaches every orientation
  /// up to its symmetry (every placement of its occupied set). Empty: not computed.
  struct ReachedOrientations {
    bool full_turn = false;
    double min = 0.0;
    double max = 0.0;
    bool full_period = false;
  };
  std::optional<ReachedOrientations> orientations_lower;
  /// How far the reference point can move: at least `lower`, at most `upper`.
  double max_displacement_lower = 0.0;
  double max_displacement_upper = 0.0;
  /// When verify tightened its bounds: the larger of the two pairs' relative gaps (upper minus
  /// lower over upper, for the displacement and for the orientation range's width), and, when it
  /// is above the tolerance asked, what stopped the tightening.
  std::optional<double> bounds_gap;
  std::string bounds_note;
  /// caged: half-width of the box about the start that the proof was made in (C-obstacles
  /// clipped to it, everything outside counted free; VerifyOptions::cage_window); 0 when whole
  /// slices made it.
  double window = 0.0;
};

/// undecided: how far the proofs got before a limit stopped them.
struct Unresolved {
  /// The width of the finest arc (radians) and its epsilon bound, a measure of how close to
  /// critical the scene is (the proofs still disagree at this resolution).
  double finest_arc = 0.0;
  double finest_epsilon = 0.0;
  /// The object touches a robot or obstacle at its pose and no translation away from the
  /// contacts was found (verify then tries a first turn out of the contact).
  bool start_in_contact = false;
};

/// What `verify` found, with its evidence: each verdict carries its own part — `cage` for
/// caged, immobilized and closed-at-samples, `witness` for escapes, `unresolved` for undecided,
/// `penetrations` for invalid — and the others are empty.
/// How a scene with curved outlines was decided (docs/theory.md, "Curved outlines"): through
/// inner polygons (a cage of them is a cage of the curves) or outer ones (an escape of them is an
/// escape), each within `tolerance` of the curves.
struct FlatteningUse {
  Rational tolerance;
  /// "inner" or "outer": the polygons whose verdict the report gives; empty when neither
  /// decided (the report is then undecided and says what each gave).
  std::string carried_by;
  Verdict inner = Verdict::Undecided;
  std::optional<Verdict> outer;  ///< empty when the inner polygons decided alone
  std::size_t pieces = 0;        ///< curve pieces over all curves
  std::size_t inner_vertices = 0, outer_vertices = 0;  ///< of the object's polygons
};

struct VerifyReport {
  std::string scene_name;  ///< the scene's `name`, if it has one
  Verdict verdict = Verdict::Undecided;
  VerifyMode mode = VerifyMode::Certified;
  Point2 reference;
  std::optional<Rational> threshold;  ///< the threshold used; empty for infinity
  std::size_t arcs = 0;               ///< arcs (certified) or sample slices (sampled) used
  int disc_vertices = 0;              ///< disc polygon corners at the last refinement (arcs with a
                                      ///< large epsilon use fewer, docs/theory.md)
  /// Certified mode: k when the object is symmetric under a turn by 2 pi / k about its reference
  /// point (k = 2 or 4) and the arcs covered only that turn (`arcs` counts them); 1 otherwise.
  int symmetry = 1;
  double seconds = 0.0;
  /// Why undecided or invalid; how an escape was found without the arc graph; what sampled
  /// mode does not prove; for a cage whose start cannot translate, that it cannot.
  std::string reason;

  std::vector<Penetration> penetrations;  ///< invalid: what the object overlaps at its pose
  std::optional<CageBounds> cage;
  std::optional<EscapeWitness> witness;  ///< escapes: the validated escape path
  std::optional<Unresolved> unresolved;

  /// Certified mode, when an arc graph was built: the final arcs by angle (for pictures).
  std::vector<ArcSpan> arc_spans;

  /// A scene with curved outlines: which polygons decided it (verify_curved).
  std::optional<FlatteningUse> flattening;
};

/// Lower-case name of a verdict: "caged", "escapes", "invalid", "undecided", "immobilized",
/// "closed-at-samples", "open-at-samples".
const char* verdict_name(Verdict verdict);

/// The verdict of a name of verdict_name; empty for any other text.
std::optional<Verdict> verdict_from_name(const std::string& name);

/// What the reports add to an arc count for a symmetric object: " over a half turn (the object
/// is symmetric under it)" for symmetry 2, the same of a quarter turn for 4, nothing for 1.
const char* arcs_period_words(int symmetry);

/// The orientations a cage allows, in words (the text report's and the HTML report's): the
/// outer bound, and what is proven reachable when known; for an object symmetric under a turn by
/// 2 pi / `symmetry`, whether every orientation up to that symmetry is reached, apart from how
/// far the object itself turns.
std::string orientations_text(const CageBounds& cage, int symmetry);

/// Caged or immobilized: closure proven.
bool proves_closure(Verdict verdict);

/// The CLI exit code of a verdict.
int verdict_exit_code(Verdict verdict);

}  // namespace cagecheck
