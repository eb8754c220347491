#include "threshold_option.hpp"

namespace cagecheck::cli {

std::optional<ThresholdOption> parse_threshold_option(const std::string& text,
                                                      std::string& problem) {
  ThresholdOption out;
  if (text == "inf" || text == ".inf" || text == "+inf" || text == "infinity") {
    out.infinite = true;
    return out;
  }
  const ParsedNumber t = parse_exact_number(text);
  if (!t.value || *t.value <= 0) {
    problem = "--threshold: expected a positive number or inf, found '" + text + "'";
    return std::nullopt;
  }
  out.value = *t.value;
  return out;
}

}  // namespace cagecheck::cli
