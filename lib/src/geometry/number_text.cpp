#include <cagecheck/geometry/number_text.hpp>

#include <charconv>
#include <cstdio>

namespace cagecheck {

std::string number_text(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v == 0 ? 0.0 : v);  // no "-0"
  return b;
}

std::string exact_or_number_text(const Rational& v) {
  const std::string exact = to_string(v);
  return exact.size() <= 12 ? exact : number_text(to_double(v));
}

std::string shortest_text(double v) {
  char b[64];
  const auto end = std::to_chars(b, b + sizeof b, v).ptr;
  return std::string(b, end);
}

}  // namespace cagecheck
