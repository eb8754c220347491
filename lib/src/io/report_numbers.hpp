// Numbers in reports (docs/cli.md): exact rationals as {exact, value} in JSON, decimals of a few
// significant digits in text (for reading only, never for a verdict).
#pragma once

#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/geometry/rational.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace cagecheck::detail {

/// {"exact": "p/q", "value": nearest double}.
inline nlohmann::json exact_json(const Rational& v) {
  return {{"exact", to_string(v)}, {"value", to_double(v)}};
}

/// `v` with `digits` significant digits (number_text: printf's %g).
inline std::string short_number(double v, int digits = 6) {
  return number_text(v, digits);
}

/// What the text reports of margin and energy add to their count of verifies: ", N of them
/// started from an earlier cage's arcs" (IncrementalVerifier), nothing for none.
inline std::string earlier_arcs_words(int verifies_from_earlier_arcs) {
  if (verifies_from_earlier_arcs <= 0) return "";
  return ", " + std::to_string(verifies_from_earlier_arcs) +
         " of them started from an earlier cage's arcs";
}

/// And ", N answered by an earlier probe's escape, followed again" (IncrementalVerifier),
/// nothing for none.
inline std::string earlier_escapes_words(int verifies_from_earlier_escapes) {
  if (verifies_from_earlier_escapes <= 0) return "";
  return ", " + std::to_string(verifies_from_earlier_escapes) +
         " answered by an earlier probe's escape, followed again";
}

}  // namespace cagecheck::detail
