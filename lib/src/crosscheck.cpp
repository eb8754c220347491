#include <cagecheck/crosscheck.hpp>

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
int column(Verdict v) {
  if (v == Verdict::Caged || v == Verdict::Immobilized) return 0;
  if (v == Verdict::Escapes) return 1;
  return 2;
}
}  // namespace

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
