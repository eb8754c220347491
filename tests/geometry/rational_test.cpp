#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/geometry/rational.hpp>

#include "geometry/exact_bounds.hpp"

#include <catch2/catch.hpp>

#include <string>

using cagecheck::exact_or_number_text;
using cagecheck::number_text;
using cagecheck::parse_exact_number;
using cagecheck::ParsedNumber;
using cagecheck::Rational;
using cagecheck::shortest_text;

TEST_CASE("decimals are read exactly", "[rational]") {
  CHECK(*parse_exact_number("0.1").value == Rational(1, 10));
  CHECK(*parse_exact_number("-2.50").value == Rational(-5, 2));
  CHECK(*parse_exact_number(".5").value == Rational(1, 2));
  CHECK(*parse_exact_number("3.").value == Rational(3));
  CHECK(*parse_exact_number("+7").value == Rational(7));
  // 0.1 + 0.2 is 0.3 exactly, unlike in doubles.
  CHECK(*parse_exact_number("0.1").value + *parse_exact_number("0.2").value ==
        *parse_exact_number("0.3").value);
}

TEST_CASE("scientific notation is read exactly", "[rational]") {
  CHECK(*parse_exact_number("1e-3").value == Rational(1, 1000));
  CHECK(*parse_exact_number("1.5e-3").value == Rational(3, 2000));
  CHECK(*parse_exact_number("2E+2").value == Rational(200));
  CHECK(*parse_exact_number("-1.25e1").value == Rational(-25, 2));
}

TEST_CASE("rationals p/q are read exactly", "[rational]") {
  CHECK(*parse_exact_number("1/3").value == Rational(1, 3));
  CHECK(*parse_exact_number("-22/7").value == Rational(-22, 7));
  CHECK(*parse_exact_number("6/4").value == Rational(3, 2));
}

TEST_CASE("non-numbers are refused with a reason", "[rational]") {
  for (const char* bad :
       {"", "abc", "1/0", "1/x", "0x10", "1e", "1e5.5", "--1", "1.2.3", "1 2", "/3", "1/-3"}) {
    INFO(bad);
    const auto parsed = parse_exact_number(bad);
    CHECK_FALSE(parsed.value.has_value());
    CHECK_FALSE(parsed.problem.empty());
  }
}

TEST_CASE("infinities and NaN are recognised as non-finite", "[rational]") {
  for (const char* bad : {".inf", "-.inf", ".NaN", "inf", "Infinity"}) {
    INFO(bad);
    const auto parsed = parse_exact_number(bad);
    CHECK_FALSE(parsed.value.has_value());
    CHECK(parsed.non_finite);
  }
}

TEST_CASE("huge exponents are refused instead of exhausting memory", "[rational]") {
  CHECK(parse_exact_number("1e1000").value.has_value());
  const auto parsed = parse_exact_number("1e1000000000");
  CHECK_FALSE(parsed.value.has_value());
  CHECK(parsed.problem.find("exponent") != std::string::npos);
}

TEST_CASE("square-root bounds hold and are tight at any magnitude", "[rational][sqrt]") {
  // Issue 18: the bounds started from a double and iterated, which hung from 1e155 on.
  std::vector<Rational> values{Rational(1, 3), Rational(2), Rational(10201, 100),
                               Rational(1, 1000003)};
  for (int e : {-900, -310, -155, -40, 40, 155, 310, 900}) {
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(e)));
    values.push_back(e > 0 ? Rational(p) * 7 / 3 : Rational(mpz_class(7), p * 3));
  }
  for (const Rational& x : values) {
    INFO(x.get_d());
    const Rational u = cagecheck::detail::sqrt_upper(x), l = cagecheck::detail::sqrt_lower(x);
    CHECK(u * u >= x);
    CHECK(l * l <= x);
    CHECK(l > 0);
    CHECK((u - l) / l < Rational(1, mpz_class(1) << 48));  // within 2^-48 relative
  }
  CHECK(cagecheck::detail::sqrt_upper(Rational(4)) == 2);  // exact squares come out exact
  CHECK(cagecheck::detail::sqrt_lower(Rational(9, 4)) == Rational(3, 2));
}

TEST_CASE("a decimal comma is named as such", "[rational]") {
  const ParsedNumber n = parse_exact_number("1,5");
  REQUIRE_FALSE(n.value);
  CHECK_THAT(n.problem, Catch::Contains("a decimal comma? numbers take a point (1.5)"));
  CHECK_THAT(parse_exact_number("1,5,2").problem, !Catch::Contains("decimal comma"));
  CHECK_THAT(parse_exact_number("x").problem, !Catch::Contains("decimal comma"));
}

TEST_CASE("numbers in text: six significant digits, short exact forms, round-trip files",
          "[rational]") {
  CHECK(number_text(1.0) == "1");
  CHECK(number_text(20.0) == "20");
  CHECK(number_text(0.6666666666666666) == "0.666667");
  CHECK(number_text(-0.0) == "0");
  CHECK(number_text(3.14159265, 3) == "3.14");
  CHECK(exact_or_number_text(Rational(2, 3)) == "2/3");
  CHECK(exact_or_number_text(Rational(-7, 2)) == "-7/2");
  CHECK(exact_or_number_text(Rational(mpz_class("123456789123"), mpz_class("7"))) ==
        number_text(123456789123.0 / 7));
  CHECK(shortest_text(0.05) == "0.05");
  CHECK(shortest_text(0.1 + 0.2) == "0.30000000000000004");
  CHECK(std::stod(shortest_text(1.0 / 3)) == 1.0 / 3);
}
