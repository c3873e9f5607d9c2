// A configuration bound `with teammates sensed` (testdata/passive_driver.cdl): the
// choice compiles through cdlc and cnlc into the controller, the in-process team
// senses the robots' teammates for it, and the team drives the course of
// testdata/hummer_course.ovl in column, wedge and line on them.

#include "course_run.hpp"
#include "passive_driver.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace {

using cohort::generated::passive_driver::PassiveDriver;
using cohort::runtime::FormationShape;
using cohort::runtime::TeammateSource;

}  // namespace

TEST_CASE("a robot bound with teammates sensed senses them, now and in range, and drives the course in formation") {
  // 25 m apart, so a formation of three spans less than the simulated sensor's 60 m and
  // every robot sees the others (at aura's 50 m a wedge's wings do not see each other,
  // and each robot centres the unit on what it sees: docs/performance.md).
  constexpr double kSpacing_m = 25.0;
  std::vector<PassiveDriver*> agents;
  auto t = course::Team::create<PassiveDriver>(cohort::sim::VehicleKind::holonomic, 3, kSpacing_m, &agents);
  REQUIRE(agents.size() == 3);
  std::string error;
  for (auto* a : agents) {
    CHECK(a->teammate_source() == TeammateSource::sensed);
    REQUIRE(a->parameters().set("formation_spacing", kSpacing_m, &error));
  }
  for (auto id : t->simulation().robot_ids()) CHECK(t->simulation().teammate_source(id) == TeammateSource::sensed);

  struct Leg {
    const char* goal;
    FormationShape shape;
    const char* name;
  };
  for (const Leg& leg : {Leg{"PP-Alpha", FormationShape::column, "column"}, Leg{"PP-Bravo", FormationShape::wedge, "wedge"},
                         Leg{"PP-Charlie", FormationShape::line, "line"}}) {
    INFO(leg.name);
    const auto r = t->leg(leg.goal, leg.shape, 15.0, 60.0, 600.0);
    course::report("passive", leg.name, r);
    REQUIRE(r.arrived);
    CHECK(r.mean_station_error_m < 0.4 * kSpacing_m);
  }
  cohort::runtime::Perception p;
  REQUIRE(t->simulation().sense(0, p));
  REQUIRE_FALSE(p.teammates.empty());
  for (const auto& mate : p.teammates) {
    CHECK(mate.age_s == 0.0);
    CHECK(mate.offset_m.norm() <= 60.0 + 1.0);  // within the sensor's range of the edge
  }
  CHECK(t->simulation().metrics().robot_collisions == 0);
}
