#include "threshold_option.hpp"

namespace cagecheck::cli {

std::optional<Threshold> parse_threshold_option(const std::string& text, std::string& problem) {
  if (text == "inf" || text == ".inf" || text == "+inf" || text == "infinity") return Threshold{};
  const ParsedNumber t = parse_exact_number(text);
  if (!t.value || *t.value <= 0) {
    problem = "--threshold: expected a positive number or inf, found '" + text + "'";
    return std::nullopt;
  }
  return Threshold{*t.value};
}

}  // namespace cagecheck::cli
