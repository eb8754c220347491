// Cross-check of the decentralized test against the exact verifier (docs/theory.md, "The paper's decentralized test").
#pragma once

#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/closure/verify.hpp>

#include <array>
#include <string>

namespace cagecheck {

struct CrosscheckOptions {
  DecentralOptions decentral;
  VerifyOptions verify;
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
  bool missed_closure() const {
    return !decentral_closed && (exact.verdict == Verdict::Caged || exact.verdict == Verdict::Immobilized);
  }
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
ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckOptions& options, int max_checks = 200);
/// The same, for a scene whose record (crosscheck_scene with the same options) is known.
ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckRecord& record,
                                       const CrosscheckOptions& options, int max_checks = 200);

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
