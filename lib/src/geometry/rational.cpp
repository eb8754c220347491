// Exact parsing of scene numbers (docs/theory.md, "Exactness": "0.1 is 1/10, never through a
// double").
#include <cagecheck/geometry/rational.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace cagecheck {
namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on `"'" + std::string(...)`.
std::string quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out.push_back('\'');
  out.append(text);
  out.push_back('\'');
  return out;
}

ParsedNumber failure(std::string problem, bool non_finite = false) {
  return ParsedNumber{std::nullopt, std::move(problem), non_finite};
}

Rational power_of_ten(unsigned long exponent) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, exponent);
  return Rational(p);
}

// Integer with optional sign: "12", "-3", "+4".
std::optional<mpz_class> parse_integer(std::string_view s) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!all_digits(s)) return std::nullopt;
  mpz_class value(std::string(s), 10);
  return negative ? mpz_class(-value) : value;
}

// "1,5": a decimal comma, most likely (numbers take a point); empty for anything else.
std::string decimal_comma_hint(std::string_view mantissa) {
  const auto comma = mantissa.find(',');
  if (comma == std::string_view::npos || comma == 0 || comma + 1 >= mantissa.size() ||
      !all_digits(mantissa.substr(0, comma)) || !all_digits(mantissa.substr(comma + 1)))
    return {};
  return ": a decimal comma? numbers take a point (" + std::string(mantissa.substr(0, comma)) +
         "." + std::string(mantissa.substr(comma + 1)) + ")";
}

}  // namespace

ParsedNumber parse_exact_number(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  if (text.empty()) return failure("expected a number, found an empty value");

  const std::string low = lower(text);
  for (const char* word : {".inf", "+.inf", "-.inf", "inf", "+inf", "-inf", "infinity", "+infinity",
                           "-infinity", ".nan", "nan"}) {
    if (low == word) return failure(quoted(text) + " is not a finite number", true);
  }

  // Rational p/q.
  if (const auto slash = text.find('/'); slash != std::string_view::npos) {
    const auto num = parse_integer(text.substr(0, slash));
    const std::string_view den_text = text.substr(slash + 1);
    if (!num || !all_digits(den_text)) {
      return failure(quoted(text) +
                     " is not a number (rationals are written p/q with integers p and q)");
    }
    const mpz_class den(std::string(den_text), 10);
    if (den == 0) return failure(quoted(text) + " divides by zero");
    Rational value(*num, den);
    value.canonicalize();
    return ParsedNumber{value, {}, false};
  }

  // Decimal with optional exponent: [+-] digits [. digits] [e [+-] digits].
  std::string_view rest = text;
  bool negative = false;
  if (rest[0] == '+' || rest[0] == '-') {
    negative = rest[0] == '-';
    rest.remove_prefix(1);
  }
  std::string_view mantissa = rest;
  std::string_view exponent_text;
  if (const auto e = rest.find_first_of("eE"); e != std::string_view::npos) {
    mantissa = rest.substr(0, e);
    exponent_text = rest.substr(e + 1);
    if (exponent_text.empty()) return failure(quoted(text) + " has an empty exponent");
  }
  std::string_view int_part = mantissa;
  std::string_view frac_part;
  if (const auto dot = mantissa.find('.'); dot != std::string_view::npos) {
    int_part = mantissa.substr(0, dot);
    frac_part = mantissa.substr(dot + 1);
  }
  const bool int_ok = int_part.empty() || all_digits(int_part);
  const bool frac_ok = frac_part.empty() || all_digits(frac_part);
  if (!int_ok || !frac_ok || (int_part.empty() && frac_part.empty())) {
    return failure(quoted(text) + " is not a number" + decimal_comma_hint(mantissa));
  }
  long exponent = 0;
  if (!exponent_text.empty()) {
    const auto e = parse_integer(exponent_text);
    if (!e) return failure(quoted(text) + " has a malformed exponent");
    if (abs(*e) > kMaxDecimalExponent) {
      return failure(quoted(text) + " has an exponent beyond +-" +
                     std::to_string(kMaxDecimalExponent));
    }
    exponent = e->get_si();
  }
  const std::string digits = std::string(int_part) + std::string(frac_part);
  const mpz_class mantissa_value(digits.empty() ? std::string("0") : digits, 10);
  exponent -= static_cast<long>(frac_part.size());
  Rational value(mantissa_value);
  if (exponent >= 0) {
    value *= power_of_ten(static_cast<unsigned long>(exponent));
  } else {
    value /= power_of_ten(static_cast<unsigned long>(-exponent));
  }
  value.canonicalize();
  if (negative) value = -value;
  return ParsedNumber{value, {}, false};
}

std::string to_string(const Rational& value) {
  return value.get_str();
}

std::string to_exact_text(const Rational& value) {
  // A finite decimal exists exactly when the denominator is 2^a 5^b; then value * 10^max(a, b)
  // is an integer.
  mpz_class den = value.get_den();
  std::size_t twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) den /= 2, ++twos;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) den /= 5, ++fives;
  if (den != 1) return value.get_str();
  const std::size_t digits = std::max(twos, fives);
  if (digits == 0) return value.get_str();
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, digits);
  const mpz_class scaled = value.get_num() * (scale / value.get_den());
  const std::string magnitude = mpz_class(abs(scaled)).get_str();
  const std::size_t whole = magnitude.size() > digits ? magnitude.size() - digits : 0;
  std::string text = scaled < 0 ? "-" : "";
  text.append(whole == 0 ? std::string("0") : magnitude.substr(0, whole));
  text.push_back('.');
  text.append(digits - (magnitude.size() - whole), '0');
  text.append(magnitude, whole, std::string::npos);
  return text;
}

double to_double(const Rational& value) {
  return value.get_d();
}

}  // namespace cagecheck
