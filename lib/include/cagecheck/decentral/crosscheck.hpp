// Cross-check of the decentralized test against the exact verifier (docs/theory.md, "The paper's
// decentralized test").
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>

#include <array>
#include <optional>
#include <string>

namespace cagecheck {

struct CrosscheckOptions {
  DecentralOptions decentral;
  /// verify's limits per scene: 20 s, not the 60 s of one verify, so that a study of thousands
  /// of scenes ends in hours; the scenes it leaves undecided are counted as such.
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.time_limit = 20;
    o.max_arcs = kRepeatedVerifyMaxArcs;
    return o;
  }();
};

/// Both answers for one scene.
struct CrosscheckRecord {
  std::string name;
  bool decentral_closed = false;
  /// The scene meets the decentralized test's preconditions (DecentralReport::preconditions);
  /// scenes that do not are counted apart: the test says nothing about them.
  bool decentral_preconditions_met = true;
  double decentral_seconds = 0;  ///< the decentralized test's time (verify's is exact.seconds)
  VerifyReport exact;
  /// Disagreements: a closure claimed where the object escapes (dangerous), or a cage missed.
  bool false_closure() const { return decentral_closed && exact.verdict == Verdict::Escapes; }
  bool missed_closure() const { return !decentral_closed && proves_closure(exact.verdict); }
};

CrosscheckRecord crosscheck_scene(const Scene& scene, const CrosscheckOptions& options);

/// A disagreement made small: robots, then walls, then object vertices, are removed one at a
/// time (greedily, first to last, repeated until nothing more can go) as long as the scene still
/// disagrees the same way (false closure stays false closure, missed stays missed; exact
/// verdicts recomputed by verify each time). Removing a vertex is tried only where the polygon
/// stays simple with nonzero area. `max_checks` bounds the work. Returns the input when it does
/// not disagree.
struct ShrunkDisagreement {
  Scene scene;
  CrosscheckRecord record;  ///< both answers for `scene` (from the last accepted check)
};
ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckOptions& options,
                                       int max_checks = 200);
/// The same, for a scene whose record (crosscheck_scene with the same options) is known.
ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckRecord& record,
                                       const CrosscheckOptions& options, int max_checks = 200);

/// "false-closure" or "missed-closure" for a disagreement, empty when the two answers agree.
std::string disagreement_kind(const CrosscheckRecord& record);

/// A disagreement as it is kept: shrunk (or not) with its answers, named by its kind and scene
/// number, its expected verdict set to the exact one.
struct KeptDisagreement {
  std::string kind;         ///< disagreement_kind of the scene as found
  std::string base_name;    ///< `false-closure-00042`
  std::string verdicts;     ///< both answers of the scene as found, in words
  Scene scene;              ///< the scene kept (shrunk unless asked not to)
  CrosscheckRecord record;  ///< both answers for `scene`
};

/// The disagreement of scene number `index` (record from crosscheck_scene), shrunk when
/// `shrink`; empty when it does not disagree.
std::optional<KeptDisagreement> keep_disagreement(std::size_t index, const Scene& scene,
                                                  const CrosscheckRecord& record,
                                                  const CrosscheckOptions& options, bool shrink);

/// Counts: rows decentralized closed / open, columns exact caged (and immobilized) / escapes /
/// undecided (and invalid).
struct ConfusionMatrix {
  std::array<std::array<long, 3>, 2> count{};
  void add(const CrosscheckRecord& r);
  long total() const;
  /// The matrix with rates, as text for people.
  std::string text() const;
};

}  // namespace cagecheck
