// Numbers as the reports print them (docs/cli.md, "Numbers"): one rule everywhere, for reading
// only (verdicts never come from these texts). In text, at most six significant digits with no
// trailing zeros (printf's %g), an exact rational in its own short form when it has one ("2/3",
// "7/2"); in files that are read back (trajectories), the shortest decimal that reads back as the
// same double ("0.05", not 0.050000000000000003).
#pragma once

#include <cagecheck/geometry/rational.hpp>

#include <string>

namespace cagecheck {

/// `v` with at most `digits` significant digits, trailing zeros dropped: 1, 0.5, 20, 3.14159.
std::string number_text(double v, int digits = 6);

/// An exact number as text: its exact form when that is at most 12 characters ("2/3", "-7/2",
/// "0.25" is written "1/4"), else number_text of its nearest double.
std::string exact_or_number_text(const Rational& v);

/// The shortest decimal text that reads back as exactly `v`.
std::string shortest_text(double v);

}  // namespace cagecheck
