// The Hummer platoon (examples/hummer_platoon/hummer_platoon.cdl, compiled CDL -> CNL
// -> C++ in the build under the ugv architecture): three Ackermann Hummers in the
// simulator drive the course of testdata/hummer_course.ovl, unit-centre referenced,
// in column, then wedge, then line, and stop at the end.

#include "course_run.hpp"
#include "hummer_platoon.hpp"

#include <catch2/catch.hpp>

namespace {

using cohort::runtime::FormationShape;
using cohort::runtime::MissionCommand;
using Hummer = cohort::generated::hummer::Hummer;

}  // namespace

TEST_CASE("the Hummer platoon drives the course in column, wedge and line") {
  std::vector<Hummer*> hummers;
  auto t = course::Team::create<Hummer>(cohort::sim::VehicleKind::ackermann, 3, 25.0, &hummers);

  struct Leg {
    const char* goal;
    FormationShape shape;
    const char* name;
  };
  const Leg legs[] = {{"PP-Alpha", FormationShape::column, "column"},
                      {"PP-Bravo", FormationShape::wedge, "wedge"},
                      {"PP-Charlie", FormationShape::line, "line"}};
  for (const auto& leg : legs) {
    INFO(leg.name);
    const auto r = t->leg(leg.goal, leg.shape, 15.0, 60.0, 600.0);
    course::report("platoon", leg.name, r);
    REQUIRE(r.arrived);
    for (auto* h : hummers) CHECK(std::string(h->state().name.view()) == "Drive");
    // In the leg's formation once it has formed (a minute in): every Hummer near
    // its station on average, within the maintain-formation controlled zone (10 m)
    // plus the slop the speed votes leave.
    CHECK(r.samples > 10);
    CHECK(r.mean_station_error_m < 9.0);
    CHECK(r.max_station_error_m < 18.0);
  }
  CHECK(t->simulation().metrics().obstacle_collisions == 0);
  CHECK(t->simulation().metrics().robot_collisions == 0);

  // STOP: the Hummers brake to a standstill.
  t->step_to(MissionCommand::stop, nullptr, FormationShape::line);
  t->run_for(15);
  for (auto* h : hummers) CHECK(std::string(h->state().name.view()) == "Wait");
  CHECK(t->fastest_mps() < 0.05);
}
