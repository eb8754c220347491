#include <cagecheck/rational.hpp>

#include <catch2/catch.hpp>

using cagecheck::parse_exact_number;
using cagecheck::Rational;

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
  for (const char* bad : {"", "abc", "1/0", "1/x", "0x10", "1e", "1e5.5", "--1", "1.2.3", "1 2", "/3", "1/-3"}) {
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
