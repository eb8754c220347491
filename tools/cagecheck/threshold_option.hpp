// The --threshold option of every command that takes one (verify, validate): a positive exact
// number or `inf`, read one way everywhere.
#pragma once

#include <cagecheck/closure/verify_options.hpp>

#include <optional>
#include <string>

namespace cagecheck::cli {

/// Reads the option's text as an escape distance (`inf`, `.inf`, `+inf`, `infinity`: no
/// threshold, whatever the scene says); nothing when it is neither a positive number nor
/// infinity (NaN, negative, zero, not a number), with `problem` saying so.
std::optional<Threshold> parse_threshold_option(const std::string& text, std::string& problem);

}  // namespace cagecheck::cli
