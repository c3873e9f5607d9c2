// Numbers written as text, and text quoted for messages and other languages.

#include "cohort/support/format_number.hpp"
#include "cohort/support/quote.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <string>

using namespace cohort::support;

TEST_CASE("shortest_number writes the shortest text that reads back exactly, and -0 as 0") {
  CHECK(shortest_number(50) == "50");
  CHECK(shortest_number(0.85) == "0.85");
  CHECK(shortest_number(-200) == "-200");
  CHECK(shortest_number(1e-7) == "1e-07");
  CHECK(shortest_number(1e300) == "1e+300");
  CHECK(shortest_number(0.1 + 0.2) == "0.30000000000000004");
  CHECK(shortest_number(-0.0) == "0");
  CHECK(shortest_number(-2.2250738585072014e-308) == "-2.2250738585072014e-308");
}

TEST_CASE("rounded_number writes six significant digits as %g does") {
  CHECK(rounded_number(0.3) == "0.3");
  CHECK(rounded_number(12345.678) == "12345.7");
  CHECK(rounded_number(1e6) == "1e+06");
  CHECK(rounded_number(-0.0) == "-0");
  CHECK(rounded_number(std::numeric_limits<double>::infinity()) == "inf");
}

TEST_CASE("exact_number writes seventeen significant digits as %.17g does") {
  CHECK(exact_number(0.3) == "0.29999999999999999");
  CHECK(exact_number(5) == "5");
  CHECK(exact_number(-1.5e-300) == "-1.5000000000000001e-300");
  CHECK(std::stod(exact_number(0.1 + 0.2)) == 0.1 + 0.2);
}

TEST_CASE("a byte is shown quoted when printable, by its code otherwise") {
  CHECK(shown_byte('x') == "'x'");
  CHECK(shown_byte(' ') == "' '");
  CHECK(shown_byte('\t') == "0x09");
  CHECK(shown_byte('\x7f') == "0x7f");
  CHECK(shown_byte('\xc3') == "0xc3");
}

TEST_CASE("a long token is cut to 40 characters for a message") {
  CHECK(shortened("PP") == "PP");
  const std::string forty(40, 'a');
  CHECK(shortened(forty) == forty);
  CHECK(shortened(forty + "b") == forty + "...");
}

TEST_CASE("double_quoted escapes quotes and backslashes between double quotes") {
  CHECK(double_quoted("") == "\"\"");
  CHECK(double_quoted("Wait") == "\"Wait\"");
  CHECK(double_quoted("say \"hi\"") == "\"say \\\"hi\\\"\"");
  CHECK(double_quoted("C:\\dir") == "\"C:\\\\dir\"");
}
