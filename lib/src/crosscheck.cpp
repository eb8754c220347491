#include <cagecheck/crosscheck.hpp>

#include "ring_geometry.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace cagecheck {

CrosscheckRecord crosscheck_scene(const Scene& scene, const CrosscheckOptions& options) {
  CrosscheckRecord r;
  r.name = scene.name.empty() ? scene.source : scene.name;
  r.decentral_closed = decentralized_test(scene, options.decentral).closed;
  r.exact = verify(scene, options.verify);
  return r;
}

namespace {

enum class Disagreement { None, FalseClosure, MissedClosure };

Disagreement kind_of(const CrosscheckRecord& r) {
  if (r.false_closure()) return Disagreement::FalseClosure;
  if (r.missed_closure()) return Disagreement::MissedClosure;
  return Disagreement::None;
}

int column(Verdict v) {
  if (v == Verdict::Caged || v == Verdict::Immobilized) return 0;
  if (v == Verdict::Escapes) return 1;
  return 2;
}
}  // namespace

ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckOptions& options, int max_checks) {
  return shrink_disagreement(scene, crosscheck_scene(scene, options), options, max_checks);
}

ShrunkDisagreement shrink_disagreement(const Scene& scene, const CrosscheckRecord& record,
                                       const CrosscheckOptions& options, int max_checks) {
  CrosscheckRecord best_record = record;
  const Disagreement wanted = kind_of(best_record);
  if (wanted == Disagreement::None) return {scene, best_record};
  Scene best = scene;
  int checks = 0;
  auto still = [&](const Scene& candidate) {
    ++checks;
    // The decentralized test first: it is cheap, and when its answer changed the candidate no
    // longer disagrees the same way, whatever verify would say (most removals end here).
    CrosscheckRecord r;
    r.name = candidate.name.empty() ? candidate.source : candidate.name;
    r.decentral_closed = decentralized_test(candidate, options.decentral).closed;
    if (r.decentral_closed != (wanted == Disagreement::FalseClosure)) return false;
    r.exact = verify(candidate, options.verify);
    if (kind_of(r) != wanted) return false;
    best_record = std::move(r);
    return true;
  };
  bool progress = true;
  while (progress && checks < max_checks) {
    progress = false;
    for (std::size_t i = 0; i < best.robots.size() && checks < max_checks;) {
      Scene candidate = best;
      candidate.robots.erase(candidate.robots.begin() + static_cast<long>(i));
      if (candidate.robots.size() >= 2 && still(candidate)) {
        best = std::move(candidate);
        progress = true;
      } else {
        ++i;
      }
    }
    for (std::size_t i = 0; i < best.object.outer.size() && best.object.outer.size() > 3 && checks < max_checks;) {
      Scene candidate = best;
      candidate.object.outer.erase(candidate.object.outer.begin() + static_cast<long>(i));
      bool valid = !geom::ring_defect(candidate.object.outer);
      for (const Ring& h : candidate.object.holes) {
        valid = valid && !geom::rings_touch(h, candidate.object.outer) &&
                geom::side_of_ring(h.front(), candidate.object.outer) == geom::Side::Inside;
      }
      if (valid && still(candidate)) {
        best = std::move(candidate);
        progress = true;
      } else {
        ++i;
      }
    }
  }
  best.name = scene.name.empty() ? "shrunk" : scene.name + " (shrunk)";
  best_record.name = best.name;
  return {best, best_record};
}

void ConfusionMatrix::add(const CrosscheckRecord& r) { ++count[r.decentral_closed ? 0 : 1][static_cast<std::size_t>(column(r.exact.verdict))]; }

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
  s << "decentralized closed  " << cell(count[0][0]) << "  " << cell(count[0][1]) << "  " << cell(count[0][2]) << "\n";
  s << "decentralized open    " << cell(count[1][0]) << "  " << cell(count[1][1]) << "  " << cell(count[1][2]) << "\n";
  const long decided_escape = count[0][1] + count[1][1];
  const long decided_caged = count[0][0] + count[1][0];
  char b[200];
  std::snprintf(b, sizeof b, "false closures: %ld of %ld escaping scenes; missed closures: %ld of %ld caged scenes; %ld scenes\n",
                count[0][1], decided_escape, count[1][0], decided_caged, total());
  s << b;
  return s.str();
}

}  // namespace cagecheck
