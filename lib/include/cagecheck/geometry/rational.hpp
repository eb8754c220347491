// Exact rational numbers and their parsing from scene text (docs/theory.md, "Exactness").
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

namespace cagecheck {

/// An exact rational number. GMP's C++ class is exposed on purpose: every verdict is decided on
/// these values, and users who build scenes in code need exact arithmetic on them too. As GMP
/// requires, every value handed to cagecheck must be canonical: `Rational(4, 8)` keeps 4/8 and
/// must be followed by `canonicalize()` (a gravity of 0/10 once crashed an exact sweep); values
/// from `parse_exact_number`, scene files and arithmetic on canonical values already are.
using Rational = mpq_class;

/// Largest decimal exponent accepted in scene text (`1e400` is fine, `1e100000` is refused):
/// a bound on the size of the numbers the geometry must carry, not a floating-point limit.
inline constexpr long kMaxDecimalExponent = 1000;

/// Result of reading a number from text: the value, or why the text is not an exact number.
struct ParsedNumber {
  std::optional<Rational> value;
  std::string problem;      ///< empty when `value` holds; otherwise a sentence for the user
  bool non_finite = false;  ///< the text was an infinity or NaN (`.inf`, `.nan`, `inf`)
};

/// Reads integers (`-3`), decimals (`0.1` is exactly 1/10), scientific notation (`1.5e-3`) and
/// rationals (`1/3`, `-22/7`) exactly from their text, never through a double.
ParsedNumber parse_exact_number(std::string_view text);

/// Exact text of a rational: `3`, `-1/3`.
std::string to_string(const Rational& value);

/// Exact text in decimal where the value has a finite decimal form (`0.125`, `-3`), else as a
/// fraction (`1/3`); `parse_exact_number` reads either back to the same value.
std::string to_exact_text(const Rational& value);

/// Nearest double (for drawing, progress and timing only, never for a verdict).
double to_double(const Rational& value);

}  // namespace cagecheck
