#include "option_checks.hpp"

#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/io/nearest_name.hpp>

#include <cmath>
#include <cstdlib>

namespace cagecheck::cli {
namespace {

// The option's value as a number, or empty when it is none (CLI11 then says it is not one).
std::optional<double> number_of(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string range_words(double lo, double hi, bool lo_included) {
  return std::string(lo_included ? "from " : "more than ") + number_text(lo, 15) +
         (lo_included ? " to " : " and at most ") + number_text(hi, 15);
}

CLI::Validator bounded(double lo, double hi, bool lo_included) {
  const std::string words = range_words(lo, hi, lo_included);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const auto v = number_of(text);
        if (!v) return "expected a number " + words + ", found '" + text + "'";
        if ((lo_included ? *v >= lo : *v > lo) && *v <= hi) return {};
        return "must be " + words + ", found " + text;
      },
      "in [" + number_text(lo, 15) + ", " + number_text(hi, 15) + "]");
}

}  // namespace

CLI::Validator in_range(double lo, double hi) {
  return bounded(lo, hi, true);
}

CLI::Validator above(double lo, double hi) {
  return bounded(lo, hi, false);
}

CLI::Validator one_of(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        for (const std::string& n : names) {
          if (n == text) return {};
        }
        const auto near = nearest_name(text, names);
        return "expected " + list + ", found '" + text + "'" +
               (near ? "; did you mean '" + *near + "'?" : "");
      },
      "one of " + list);
}

bool positive_exact(const std::string& option, const std::string& text,
                    std::optional<Rational>& out, std::string& problem) {
  if (text.empty()) return true;
  const ParsedNumber parsed = parse_exact_number(text);
  if (!parsed.value || *parsed.value <= 0) {
    problem = option + " must be a positive number, found '" + text + "'";
    return false;
  }
  out = *parsed.value;
  return true;
}

bool flatten_tolerance(const std::string& text, std::optional<Rational>& out,
                       std::string& problem) {
  return positive_exact("--flatten-tolerance", text, out, problem);
}

}  // namespace cagecheck::cli
