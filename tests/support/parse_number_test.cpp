// The one number parser: whole words only, decimal, finite, no overflow.

#include "cohort/support/parse_number.hpp"

#include <catch2/catch.hpp>

#include <cstdint>

using namespace cohort::support;

TEST_CASE("parse_finite_number takes a whole finite decimal number and nothing else") {
  double x = 7;
  CHECK(parse_finite_number("2", &x));
  CHECK(x == 2);
  CHECK(parse_finite_number("-0.5", &x));
  CHECK(x == -0.5);
  CHECK(parse_finite_number("1e3", &x));
  CHECK(x == 1000);
  CHECK(parse_finite_number(".5", &x));
  CHECK(x == 0.5);
  CHECK(parse_finite_number("5.", &x));
  CHECK(x == 5);
  CHECK(parse_finite_number("+1.5", &x));
  CHECK(x == 1.5);
  CHECK(parse_finite_number("1e+300", &x));
  CHECK(x == 1e300);
  x = 7;
  for (const char* bad : {"", "2x", "x2", "inf", "-inf", "nan", "infinity", "1e999", "1e-400", " 2", "2 ", "0x10",
                          "1.2.3", "+-1", "++1", "+", "-", ".", "1e"}) {
    INFO(bad);
    CHECK_FALSE(parse_finite_number(bad, &x));
    CHECK(x == 7);  // untouched
  }
}

TEST_CASE("a '+' is refused where the syntax refuses it, a '-' never") {
  double x = 7;
  CHECK_FALSE(parse_finite_number("+1", &x, PlusSign::refused));
  CHECK(x == 7);
  CHECK(parse_finite_number("-1", &x, PlusSign::refused));
  CHECK(x == -1);
  long long n = 7;
  CHECK_FALSE(parse_whole_number("+3", &n, PlusSign::refused));
  CHECK(parse_whole_number("+3", &n));
  CHECK(n == 3);
}

TEST_CASE("parse_whole_number takes base-10 whole numbers within its type") {
  long long n = 7;
  CHECK(parse_whole_number("42", &n));
  CHECK(n == 42);
  CHECK(parse_whole_number("-3", &n));
  CHECK(n == -3);
  n = 7;
  for (const char* bad : {"", "4.2", "0x10", "99999999999999999999", "12a", " 1", "+-1"}) {
    INFO(bad);
    CHECK_FALSE(parse_whole_number(bad, &n));
    CHECK(n == 7);
  }
  std::uint64_t u = 7;
  CHECK(parse_whole_number("18446744073709551615", &u));
  CHECK(u == 18446744073709551615u);
  u = 7;
  for (const char* bad : {"-1", "18446744073709551616", "1e3", ""}) {
    INFO(bad);
    CHECK_FALSE(parse_whole_number(bad, &u));
    CHECK(u == 7);
  }
}

TEST_CASE("a word looks numeric when a digit comes first, after a sign and a point at most") {
  for (const char* word : {"50", "-200", "+1.5", ".5", "-.5", "3x", "1.2.3"}) {
    INFO(word);
    CHECK(looks_numeric(word));
  }
  for (const char* word : {"", "x3", "-", "+.", "..5", "--1", "PP"}) {
    INFO(word);
    CHECK_FALSE(looks_numeric(word));
  }
}
