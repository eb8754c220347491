#include "gravity_option.hpp"

#include <cagecheck/geometry/rational.hpp>

namespace cagecheck::cli {

std::optional<Point2> parse_gravity_option(const std::string& text, std::string& problem) {
  const std::size_t comma = text.find(',');
  if (comma != std::string::npos) {
    const ParsedNumber x = parse_exact_number(text.substr(0, comma));
    const ParsedNumber y = parse_exact_number(text.substr(comma + 1));
    if (x.value && y.value && (*x.value != 0 || *y.value != 0)) return Point2{*x.value, *y.value};
  }
  problem = "--gravity: expected GX,GY (two numbers, not both zero), found '" + text + "'";
  return std::nullopt;
}

std::optional<Rational> parse_mass_option(const std::string& text, std::string& problem) {
  const ParsedNumber m = parse_exact_number(text);
  if (m.value && *m.value > 0) return *m.value;
  problem = "--mass: expected a positive number, found '" + text + "'";
  return std::nullopt;
}

}  // namespace cagecheck::cli
