// The --gravity and --mass options of `energy` and `report`: exact numbers, read one way
// everywhere.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <optional>
#include <string>

namespace cagecheck::cli {

/// "GX,GY" read exactly, as scene numbers are; nothing when malformed or both zero, with
/// `problem` saying so.
std::optional<Point2> parse_gravity_option(const std::string& text, std::string& problem);

/// A positive exact number; nothing otherwise, with `problem` saying so.
std::optional<Rational> parse_mass_option(const std::string& text, std::string& problem);

}  // namespace cagecheck::cli
