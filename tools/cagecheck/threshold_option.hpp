// The --threshold option of every command that takes one (verify, validate): a positive exact
// number or `inf`, read one way everywhere.
#pragma once

#include <cagecheck/geometry/rational.hpp>

#include <optional>
#include <string>

namespace cagecheck::cli {

/// The escape distance a command was given.
struct ThresholdOption {
  bool infinite = false;          ///< `inf` or `.inf`: no threshold, whatever the scene says
  std::optional<Rational> value;  ///< a positive number
};

/// Reads the option's text; nothing when it is neither a positive number nor `inf` (NaN,
/// negative, zero, not a number), with `problem` saying so.
std::optional<ThresholdOption> parse_threshold_option(const std::string& text,
                                                      std::string& problem);

}  // namespace cagecheck::cli
