#include "cohort/support/text.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <string_view>

using namespace cohort::support;

TEST_CASE("same_text_ignoring_case folds ASCII letters only") {
  CHECK(same_text_ignoring_case("MoveTo", "MOVETO"));
  CHECK(same_text_ignoring_case("", ""));
  CHECK_FALSE(same_text_ignoring_case("MOVETO", "MOVET"));
  CHECK_FALSE(same_text_ignoring_case("a-b", "a_b"));
  CHECK_FALSE(same_text_ignoring_case("\xc3\xa9", "\xc3\x89"));  // é and É: not ASCII
}

TEST_CASE("upper_text and lower_text change ASCII letters and keep the rest") {
  CHECK(upper_text("line-left 2a") == "LINE-LEFT 2A");
  CHECK(lower_text("Wedge-RIGHT_3") == "wedge-right_3");
}

TEST_CASE("listed joins words with commas and the conjunction before the last") {
  constexpr std::array<std::string_view, 3> three{"a", "b", "c"};
  CHECK(listed(three, "or") == "a, b or c");
  CHECK(listed(three, "") == "a, b, c");
  constexpr std::array<std::string_view, 1> one{"a"};
  CHECK(listed(one, "or") == "a");
  CHECK(listed({}, "or").empty());
}
