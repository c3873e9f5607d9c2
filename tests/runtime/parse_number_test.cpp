// The tools' number words: whole words only, finite, no overflow.

#include "cohort/runtime/parse_number.hpp"

#include <catch2/catch.hpp>

using cohort::runtime::parse_finite_number;
using cohort::runtime::parse_whole_number;

TEST_CASE("parse_finite_number takes a whole finite number word and nothing else") {
  double x = 7;
  CHECK(parse_finite_number("2", &x));
  CHECK(x == 2);
  CHECK(parse_finite_number("-0.5", &x));
  CHECK(x == -0.5);
  CHECK(parse_finite_number("1e3", &x));
  CHECK(x == 1000);
  x = 7;
  for (const char* bad : {"", "2x", "x2", "inf", "nan", "1e999", " 2", "2 "}) {
    INFO(bad);
    CHECK_FALSE(parse_finite_number(bad, &x));
    CHECK(x == 7);  // untouched
  }
}

TEST_CASE("parse_whole_number takes base-10 whole numbers within long long") {
  long long n = 7;
  CHECK(parse_whole_number("42", &n));
  CHECK(n == 42);
  CHECK(parse_whole_number("-3", &n));
  CHECK(n == -3);
  n = 7;
  for (const char* bad : {"", "4.2", "0x10", "99999999999999999999", "12a"}) {
    INFO(bad);
    CHECK_FALSE(parse_whole_number(bad, &n));
    CHECK(n == 7);
  }
}
