// Cross-check of the decentralized test against the exact verifier (DESIGN.md section 5).
#pragma once

#include <cagecheck/decentralized.hpp>
#include <cagecheck/verify.hpp>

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
  VerifyReport exact;
  /// Disagreements: a closure claimed where the object escapes (dangerous), or a cage missed.
  bool false_closure() const { return decentral_closed && exact.verdict == Verdict::Escapes; }
  bool missed_closure() const {
    return !decentral_closed && (exact.verdict == Verdict::Caged || exact.verdict == Verdict::Immobilized);
  }
};

CrosscheckRecord crosscheck_scene(const Scene& scene, const CrosscheckOptions& options);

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
