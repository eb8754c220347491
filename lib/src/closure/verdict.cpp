// Verdict names and exit codes (docs/cli.md, "Exit codes").
#include <cagecheck/closure/verdict.hpp>

namespace cagecheck {

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::Caged:
      return "caged";
    case Verdict::Escapes:
      return "escapes";
    case Verdict::Invalid:
      return "invalid";
    case Verdict::Undecided:
      return "undecided";
    case Verdict::Immobilized:
      return "immobilized";
    case Verdict::ClosedAtSamples:
      return "closed-at-samples";
    case Verdict::OpenAtSamples:
      return "open-at-samples";
  }
  return "undecided";
}

std::optional<Verdict> verdict_from_name(const std::string& name) {
  for (const Verdict v : {Verdict::Caged, Verdict::Escapes, Verdict::Invalid, Verdict::Undecided,
                          Verdict::Immobilized, Verdict::ClosedAtSamples, Verdict::OpenAtSamples}) {
    if (name == verdict_name(v)) return v;
  }
  return std::nullopt;
}

bool proves_closure(Verdict verdict) {
  return verdict == Verdict::Caged || verdict == Verdict::Immobilized;
}

int verdict_exit_code(Verdict verdict) {
  switch (verdict) {
    case Verdict::Caged:
      return 0;
    case Verdict::Escapes:
      return 1;
    case Verdict::Invalid:
      return 2;
    case Verdict::Undecided:
      return 3;
    case Verdict::Immobilized:
      return 4;
    case Verdict::ClosedAtSamples:
      return 5;
    case Verdict::OpenAtSamples:
      return 6;
  }
  return 3;
}

const char* arcs_period_words(int symmetry) {
  if (symmetry == 2) return " over a half turn (the object is symmetric under it)";
  if (symmetry == 4) return " over a quarter turn (the object is symmetric under it)";
  return "";
}

}  // namespace cagecheck
