// Pose scripts: what parse_pose_script reads, and a failing example for every kind of
// diagnostic in its catalogue (cohort/body/pose_script_kinds.hpp), rendered whole.

#include "cohort/body/pose_script.hpp"
#include "cohort/body/pose_script_kinds.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

using namespace cohort::body;
using cohort::support::Diagnostics;

namespace {

// One failing script per kind, and the diagnostic it renders.
struct Example {
  std::string script;
  std::string rendered;
};

const std::map<std::string, Example, std::less<>> kExamples{
    {"expected_at",
     {"go 1 2 3\n", "p:1:1: error: expected 'at TIME_S X_M Y_M [HEADING_DEG]', found 'go'\ngo 1 2 3\n^\n"}},
    {"missing_numbers",
     {"at 1 2\n",
      "p:1:7: error: a waypoint needs a time, x and y: at TIME_S X_M Y_M [HEADING_DEG]\nat 1 2\n      ^\n"}},
    {"too_many_numbers",
     {"at 1 2 3 4 5\n",
      "p:1:12: error: too many numbers: at TIME_S X_M Y_M [HEADING_DEG]\nat 1 2 3 4 5\n           ^\n"}},
    {"bad_number", {"at 1 x 3\n", "p:1:6: error: 'x' is not a finite number\nat 1 x 3\n     ^\n"}},
    {"negative_time", {"at -1 2 3\n", "p:1:4: error: a waypoint's time must be >= 0\nat -1 2 3\n   ^\n"}},
    {"time_not_increasing",
     {"at 2 0 0\nat 2 1 1\n",
      "p:2:4: error: times must increase: this one is not after the line before's\nat 2 1 1\n   ^\n"}},
    {"no_waypoint",
     {"# nothing\n\n",
      "p:1:1: error: the script has no waypoint: write 'at TIME_S X_M Y_M [HEADING_DEG]' lines\n"
      "# nothing\n^\n"}},
};

}  // namespace

TEST_CASE("a pose script is waypoints at increasing times, with comments and blank lines") {
  Diagnostics diagnostics;
  std::vector<ScriptWaypoint> waypoints;
  REQUIRE(parse_pose_script("p", "# start\nat 0 10 47.5\n\nat 2.5 12 47.5 90  # turned\n", &waypoints, diagnostics));
  CHECK(diagnostics.all().empty());
  REQUIRE(waypoints.size() == 2);
  CHECK(waypoints[1].time_s == 2.5);
  CHECK(waypoints[1].pose.position_m.x() == 12);
  CHECK(waypoints[1].pose.heading_rad == Approx(1.5707963267948966));
}

TEST_CASE("every pose-script diagnostic kind has a failing example, rendered whole") {
  REQUIRE(kExamples.size() == pose_script_diagnostic_kinds().size());
  for (const auto& kind : pose_script_diagnostic_kinds()) {
    INFO(std::string(kind.name));
    CHECK_FALSE(kind.summary.empty());
    const auto example = kExamples.find(kind.name);
    REQUIRE(example != kExamples.end());
    Diagnostics diagnostics;
    std::vector<ScriptWaypoint> waypoints;
    CHECK_FALSE(parse_pose_script("p", example->second.script, &waypoints, diagnostics));
    REQUIRE(diagnostics.all().size() == 1);
    CHECK(diagnostics.all()[0].kind == kind.id);
    CHECK(pose_script_kind_of(diagnostics.all()[0]) == &kind);
    CHECK(diagnostics.render() == example->second.rendered);
  }
}
