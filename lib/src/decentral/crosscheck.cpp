#include <cagecheck/decentral/crosscheck.hpp>

#include "geometry/ring_geometry.hpp"

#include <cagecheck/closure/incremental_verifier.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>

namespace cagecheck {

namespace {

// One scene's record. With `decentral_must_say`, the decentralized test (cheap) runs first and,
// when its answer differs, verify (expensive) is skipped and nothing is returned: the shrinking
// below asks this of each candidate, most of which fail right there. With `verifier`, verify runs
// through it (the shrinking's candidates are one scene less a robot, a wall or a corner: a robot
// or wall fewer keeps every escape of the scene before, which the verifier offers first).
std::optional<CrosscheckRecord> record_of(const Scene& scene, const CrosscheckOptions& options,
                                          std::optional<bool> decentral_must_say,
                                          IncrementalVerifier* verifier = nullptr) {
  CrosscheckRecord r;
  r.name = scene.name.empty() ? scene.source : scene.name;
  const DecentralReport decentral = decentralized_test(scene, options.decentral);
  r.decentral_closed = decentral.closed;
  r.decentral_preconditions_met = decentral.preconditions_met();
  r.decentral_seconds = decentral.seconds;
  if (decentral_must_say && r.decentral_closed != *decentral_must_say) return std::nullopt;
  r.exact = verifier ? verifier->verify(scene) : verify(scene, options.verify);
  return r;
}

}  // namespace

CrosscheckRecord crosscheck_scene(const Scene& scene, const CrosscheckOptions& options) {
  return *record_of(scene, options, std::nullopt);
}

namespace {

enum class Disagreement { None, FalseClosure, MissedClosure };

Disagreement kind_of(const CrosscheckRecord& r) {
  if (r.false_closure()) return Disagreement::FalseClosure;
  if (r.missed_closure()) return Disagreement::MissedClosure;
  return Disagreement::None;
}

int column(Verdict v) {
  if (proves_closure(v)) return 0;
  if (v == Verdict::Escapes) return 1;
  return 2;
}
}  // namespace

ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckOptions& options,
                                       int max_checks) {
  return shrink_disagreement(scene, crosscheck_scene(scene, options), options, max_checks);
}

ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckRecord& record,
                                       const CrosscheckOptions& options, int max_checks) {
  CrosscheckRecord best_record = record;
  const Disagreement wanted = kind_of(best_record);
  if (wanted == Disagreement::None) return {scene, best_record};
  Scene best = scene;
  int checks = 0;
  IncrementalVerifier verifier(options.verify);
  auto still = [&](const Scene& candidate) {
    ++checks;
    std::optional<CrosscheckRecord> r =
        record_of(candidate, options, wanted == Disagreement::FalseClosure, &verifier);
    if (!r || kind_of(*r) != wanted) return false;
    best_record = std::move(*r);
    return true;
  };
  bool progress = true;
  // Removes the elements of one of the scene's lists, first to last, while the disagreement
  // stays and at least `keep` are left; `valid` rejects candidates that are no longer a scene.
  auto remove_while_still = [&](auto list_of, std::size_t keep, auto valid) {
    for (std::size_t i = 0;
         i < list_of(best).size() && list_of(best).size() > keep && checks < max_checks;) {
      Scene candidate = best;
      auto& list = list_of(candidate);
      list.erase(list.begin() + static_cast<long>(i));
      if (valid(candidate) && still(candidate)) {
        best = std::move(candidate);
        progress = true;
      } else {
        ++i;
      }
    }
  };
  auto any_scene = [](const Scene&) { return true; };
  auto simple_object = [](const Scene& candidate) {
    bool valid = !geom::ring_defect(candidate.object.outer);
    for (const Ring& h : candidate.object.holes) {
      valid = valid && !geom::rings_touch(h, candidate.object.outer) &&
              geom::side_of_ring(h.front(), candidate.object.outer) == geom::Side::Inside;
    }
    return valid;
  };
  while (progress && checks < max_checks) {
    progress = false;
    remove_while_still(
        [](Scene & s) -> auto& { return s.robots; }, 2, any_scene);
    // Walls next: the decentralized test never sees them (docs/theory.md, "The paper's
    // decentralized test"), so a wall that the disagreement does not need is only clutter in the
    // saved scene.
    remove_while_still(
        [](Scene & s) -> auto& { return s.obstacles; }, 0, any_scene);
    remove_while_still(
        [](Scene & s) -> auto& { return s.object.outer; }, 3, simple_object);
  }
  best.name = scene.name.empty() ? "shrunk" : scene.name + " (shrunk)";
  best_record.name = best.name;
  return {best, best_record};
}

std::string disagreement_kind(const CrosscheckRecord& r) {
  return r.false_closure() ? "false-closure" : r.missed_closure() ? "missed-closure" : "";
}

std::optional<KeptDisagreement> keep_disagreement(std::size_t index, const Scene& scene,
                                                  const CrosscheckRecord& r,
                                                  const CrosscheckOptions& options, bool shrink) {
  const std::string kind = disagreement_kind(r);
  if (kind.empty()) return std::nullopt;
  // Kept shrunk to the fewest robots and object vertices that still disagree.
  ShrunkDisagreement shrunk =
      shrink ? shrink_disagreement(scene, r, options) : ShrunkDisagreement{scene, r};
  shrunk.scene.expected_verdict = verdict_name(shrunk.record.exact.verdict);
  char base[64];
  std::snprintf(base, sizeof base, "%s-%05zu", kind.c_str(), index);
  const std::string verdicts = std::string("decentralized test ") +
                               (r.decentral_closed ? "closed" : "open") + ", exact verdict " +
                               verdict_name(r.exact.verdict);
  return KeptDisagreement{kind, base, verdicts, std::move(shrunk.scene), std::move(shrunk.record)};
}

void ConfusionMatrix::add(const CrosscheckRecord& r) {
  ++count[r.decentral_closed ? 0 : 1][static_cast<std::size_t>(column(r.exact.verdict))];
}

long ConfusionMatrix::total() const {
  long t = 0;
  for (const auto& row : count) {
    for (long c : row) t += c;
  }
  return t;
}

std::string ConfusionMatrix::text() const {
  std::ostringstream s;
  const double n = std::max(1L, total());
  auto cell = [&](long c) {
    char b[48];
    std::snprintf(b, sizeof b, "%8ld (%5.1f%%)", c, 100.0 * c / n);
    return std::string(b);
  };
  s << "                         exact caged        exact escapes      exact undecided\n";
  s << "decentralized closed  " << cell(count[0][0]) << "  " << cell(count[0][1]) << "  "
    << cell(count[0][2]) << "\n";
  s << "decentralized open    " << cell(count[1][0]) << "  " << cell(count[1][1]) << "  "
    << cell(count[1][2]) << "\n";
  const long decided_escape = count[0][1] + count[1][1];
  const long decided_caged = count[0][0] + count[1][0];
  char b[200];
  std::snprintf(b, sizeof b,
                "false closures: %ld of %ld escaping scenes; missed closures: %ld of %ld caged "
                "scenes; %ld scenes\n",
                count[0][1], decided_escape, count[1][0], decided_caged, total());
  s << b;
  return s.str();
}

}  // namespace cagecheck
