// Object closure over every orientation: `cagecheck verify` (docs/theory.md, "What the answers
// mean" and "Over every orientation").
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/slice/free_slice.hpp>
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

/// Options of `verify`; each maps to one CLI flag (docs/cli.md).
struct VerifyOptions {
  VerifyMode mode = VerifyMode::Certified;
  std::optional<Rational> threshold;  ///< overrides the scene's threshold when set
  bool threshold_infinite = false;    ///< overrides the scene's threshold with infinity
  int slices = 360;                   ///< sampled mode: number of sample orientations K
  int initial_arcs = 32;              ///< certified mode: arcs of the first partition
  int max_arcs = 4096;                ///< certified mode: refinement stops here
  double time_limit = 60.0;           ///< seconds; then `undecided`
  int disc_vertices = 32;             ///< corners of the first disc polygons
  int max_disc_vertices = 256;        ///< the disc polygons are refined up to this many corners
  /// certified mode: first try to slide the object straight out at its start orientation (a
  /// floating-point plan, validated exactly like every witness). Off: the slices alone decide,
  /// as before this shortcut existed (for measuring it and for testing the slice search).
  bool straight_slides = true;
  /// certified mode: first try to prove a cage from C-obstacles clipped to a box about the start
  /// (everything outside it counted free: still a superset of the free space, docs/theory.md,
  /// "Over every orientation"), falling back to whole slices when the start's component reaches the
  /// box. Off: whole slices only (for measuring it and for testing).
  bool cage_window = true;
};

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

/// What `verify` found, with its evidence.
struct VerifyReport {
  std::string scene_name;  ///< the scene's `name`, if it has one
  Verdict verdict = Verdict::Undecided;
  VerifyMode mode = VerifyMode::Certified;
  Point2 reference;
  std::optional<Rational> threshold;  ///< the threshold used; empty for infinity
  std::size_t arcs = 0;               ///< arcs (certified) or sample slices (sampled) used
  int disc_vertices = 0;              ///< disc polygon corners at the last refinement (arcs with a
                                      ///< large epsilon use fewer, docs/theory.md)
  double seconds = 0.0;
  std::string reason;  ///< why undecided or invalid; what sampled mode does not prove
  /// Undecided: the object touches a robot or obstacle at its pose and no translation away from
  /// the contacts was found (verify then tries a first turn out of the contact).
  bool start_in_contact = false;

  std::vector<Penetration> penetrations;  ///< invalid: what the object overlaps at its pose

  // caged / immobilized: reachable orientations (radians relative to the file's pose, rigorous
  // outer bounds) and how far the reference point can move (lower and upper bounds).
  bool full_turn = false;
  double orientation_min = 0.0;
  double orientation_max = 0.0;
  double max_displacement_lower = 0.0;
  double max_displacement_upper = 0.0;
  /// caged: half-width of the box about the start that the proof was made in (C-obstacles
  /// clipped to it, everything outside counted free; VerifyOptions::cage_window); 0 when whole
  /// slices made it.
  double cage_window = 0.0;

  /// escapes: the validated escape path.
  std::optional<EscapeWitness> witness;

  /// undecided: the width of the finest arc (radians) and its epsilon bound, a measure of how
  /// close to critical the scene is (proofs still disagree at this resolution).
  double finest_arc = 0.0;
  double finest_epsilon = 0.0;

  /// Certified mode, when an arc graph was built: the final arcs by angle (for pictures).
  std::vector<ArcSpan> arc_spans;
};

/// Why `verify` would answer `invalid` for a scene that reads well: outside the supported range,
/// or the object overlapping robots or obstacles at its pose (one line each); empty when
/// nothing. `cagecheck check` reports these too.
std::vector<std::string> invalid_scene_problems(const Scene& scene);

/// Decides object closure for the scene. Never throws for a valid scene except on internal
/// errors (std::logic_error).
VerifyReport verify(const Scene& scene, const VerifyOptions& options = {});

/// Lower-case name of a verdict: "caged", "escapes", "invalid", "undecided", "immobilized",
/// "closed-at-samples", "open-at-samples".
const char* verdict_name(Verdict verdict);

/// The verdict of a name of verdict_name; empty for any other text.
std::optional<Verdict> verdict_from_name(const std::string& name);

/// The CLI exit code of a verdict.
int verdict_exit_code(Verdict verdict);

}  // namespace cagecheck
