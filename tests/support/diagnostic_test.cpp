#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

using namespace cohort::support;

namespace {

// Three kinds of a catalogue of the tests' own.
constexpr DiagnosticKindId kBadNumber{"test", 0, Severity::error};
constexpr DiagnosticKindId kTab{"test", 1, Severity::warning};
constexpr DiagnosticKindId kFirst{"test", 2, Severity::note};

}  // namespace

TEST_CASE("diagnostics render file, line and column with the source line and a caret") {
  Diagnostics d;
  d.add_source("team.ovl", "PP Charlie 50 400\nPP Delta x 400\n\tOBSTACLE 1 2\n");
  d.report(kBadNumber, {"team.ovl", 2, 10}, "'x' is not a number");
  d.report(kTab, {"team.ovl", 3, 2}, "tab before the keyword");
  d.report(kFirst, {"other.ovl", 7, 1}, "first defined here");
  CHECK(d.error_count() == 1);
  CHECK(d.warning_count() == 1);
  CHECK(d.has_errors());
  REQUIRE(d.all().size() == 3);
  CHECK(d.render() ==
        "team.ovl:2:10: error: 'x' is not a number\n"
        "PP Delta x 400\n"
        "         ^\n"
        "team.ovl:3:2: warning: tab before the keyword\n"
        "\tOBSTACLE 1 2\n"
        "\t^\n"
        "other.ovl:7:1: note: first defined here\n");
}

TEST_CASE("each diagnostic carries the kind it was reported with, and its kind's severity") {
  Diagnostics d;
  d.report(kTab, {"f", 1, 1}, "one");
  d.report(kBadNumber, {"f", 2, 1}, "two");
  REQUIRE(d.all().size() == 2);
  CHECK(d.all()[0].kind == kTab);
  CHECK(d.all()[0].severity() == Severity::warning);
  CHECK(d.all()[1].kind == kBadNumber);
  CHECK(d.all()[1].severity() == Severity::error);
  // Kinds are told apart by catalogue and place, never by text.
  CHECK_FALSE(d.all()[0].kind == kBadNumber);
  CHECK_FALSE((DiagnosticKindId{"other", 0, Severity::error} == kBadNumber));
  CHECK_FALSE(Diagnostic{}.kind == kBadNumber);
}

TEST_CASE("a diagnostic past the end of its source still renders its first line") {
  Diagnostics d;
  d.add_source("f", "one line");
  d.report(kBadNumber, {"f", 5, 3}, "beyond");
  CHECK(d.render() == "f:5:3: error: beyond\n");
  CHECK(render_diagnostic({"f", 1, 9}, "error", "at the end", "one line") == "f:1:9: error: at the end\none line\n        ^\n");
}
