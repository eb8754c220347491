// The checks of option values (docs/cli.md): each says what it expected and what it found, in the
// reports' numbers ("must be from 4 to 4194304, found 2"), and a misspelt name gets the nearest
// one ("--mode sample: expected certified or sampled; did you mean 'sampled'?"). CLI11's own
// checks print "Value -5 not in range 0.000000 to 10000000.000000".
#pragma once

#include <cagecheck/geometry/rational.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck::cli {

/// A number from `lo` to `hi`, both included.
CLI::Validator in_range(double lo, double hi);

/// A number above `lo` (not included) and at most `hi`: a time limit of 0 would answer
/// undecided at once.
CLI::Validator above(double lo, double hi);

/// One of `names`.
CLI::Validator one_of(const std::vector<std::string>& names);

/// An option's positive exact number (`option` names it in the problem): `out` empty when `text`
/// is; false with `problem` when it is not a positive number.
bool positive_exact(const std::string& option, const std::string& text,
                    std::optional<Rational>& out, std::string& problem);

/// --flatten-tolerance, exactly from its text: `out` empty when `text` is; false with `problem`
/// when it is not a positive number.
bool flatten_tolerance(const std::string& text, std::optional<Rational>& out, std::string& problem);

}  // namespace cagecheck::cli
