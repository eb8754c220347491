// Verifying a run of related scenes — the probes of `margin` and `energy`, which differ from one
// another in their robots' radii or a ceiling: each certified verify starts from the arcs with
// which the last cage of the same object was proven (docs/theory.md, "Starting from earlier
// arcs"). A probe near the critical value needs those arcs again, and the rounds of refinement
// that would find them are skipped. And a probe that the last escapes' paths still let out is
// answered by them, validated again (docs/theory.md, "Earlier escapes").
#pragma once

#include <cagecheck/closure/verify.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace cagecheck {

/// Arcs to start a verify from, with their disc polygons' corners (VerifyOptions::start_arcs).
struct StartArcs {
  std::vector<std::pair<double, double>> arcs;  ///< [lo, hi], radians; empty: a fresh start
  int disc_vertices = 0;
  /// A report's final arcs (empty where it built no arc graph).
  static StartArcs of(const VerifyReport& report);
  /// `options` started from them (unchanged when there are none): the disc polygons' corners
  /// raised to theirs, within the options' own maximum.
  VerifyOptions applied_to(VerifyOptions options) const;
};

/// The start for a probe between a cage and an escape of the same object: at each orientation
/// the coarser of their two partitions (both are halvings of the same first arcs, so any two of
/// their arcs are nested or apart: the arcs contained in no other arc of either), and the
/// coarser disc polygons. A probe near the critical value needs the cage's narrow arcs at its
/// leaks again; a cage proven far finer than the escape beside it needed would cost that escape
/// more than its own rounds (docs/theory.md, "Starting from earlier arcs").
StartArcs coarser_arcs(const StartArcs& cage, const StartArcs& escape);

class IncrementalVerifier {
 public:
  /// `options`: those of every verify (VerifyOptions::start_arcs is set by the verifier).
  explicit IncrementalVerifier(VerifyOptions options = {});

  /// verify(scene, options) with the construction's options, started from the arcs of the
  /// last cage this verifier proved for the same object at the same reference point (caged, or
  /// immobilized with an arc graph) — where an escape of that object was found through the arc
  /// graph too, the coarser of the two partitions at each orientation — with the coarser disc
  /// polygons of the two; a fresh start without a cage.
  /// Before any of that, in certified mode (under a ceiling, each held under it), the escapes it
  /// found last for the same object, pose and threshold (the newest first, and followed again with
  /// this scene's clearances when it fails as found): the first that the independent validator
  /// passes for this scene is the report, an escape like any other (docs/theory.md, "Earlier
  /// escapes"). A probe with the robots a little smaller, moved a little off the escape's way, or
  /// an obstacle gone is often let out by the same path.
  VerifyReport verify(const Scene& scene);
  /// The same with other options for this call (a ceiling that changes from probe to probe).
  VerifyReport verify(const Scene& scene, const VerifyOptions& options);

  /// Only the first step of verify(scene): the report of the first kept escape that the validator
  /// passes for `scene` (as found, or the newest followed again with steps sized by this scene's
  /// clearances), without verifying anything when none does. Counted as a verify when it answers.
  std::optional<VerifyReport> earlier_escape(const Scene& scene);

  /// How many verifies ran, how many of them started from an earlier cage's arcs, and how many
  /// were answered by an earlier escape, validated again (no slices at all).
  int verifies() const { return verifies_; }
  int started_from_earlier_arcs() const { return started_from_earlier_arcs_; }
  int earlier_escapes_reused() const { return earlier_escapes_reused_; }

  /// How many earlier escapes are kept to be tried again.
  static constexpr std::size_t kKeptEscapes = 3;

 private:
  // The final arcs of a decided verify, and of which object.
  struct DecidedArcs {
    PolygonWithHoles object;
    Point2 reference;
    StartArcs arcs;
  };
  // An escape found, with what it escaped from: a witness starts at the file's pose and ends
  // beyond the threshold, so only a scene with the same object, pose and threshold can reuse it.
  struct FoundEscape {
    PolygonWithHoles object;
    Point2 reference;
    std::optional<Rational> threshold;
    EscapeWitness witness;
  };
  static bool same_object(const std::optional<DecidedArcs>& arcs, const Scene& scene);
  std::optional<VerifyReport> reused_escape(const Scene& scene, const VerifyOptions& options);
  void keep_escape(const Scene& scene, const VerifyOptions& options, const EscapeWitness& w);
  VerifyOptions options_;
  std::optional<DecidedArcs> last_cage_;
  std::optional<DecidedArcs> last_escape_;
  std::vector<FoundEscape> escapes_;  // the newest last
  int verifies_ = 0;
  int started_from_earlier_arcs_ = 0;
  int earlier_escapes_reused_ = 0;
};

}  // namespace cagecheck
