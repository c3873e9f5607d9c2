// One assemblage on two robot types (examples/two_robots/two_robots.cdl): the agent
// Driver compiled under AuRA for the holonomic robot and under UGV for the Hummer,
// each team of three driving the same course (testdata/hummer_course.ovl) in the
// simulator: column, wedge, line, then STOP.

#include "course_run.hpp"
#include "two_robots_holonomic.hpp"
#include "two_robots_hummer.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace {

using cohort::runtime::FormationShape;
using cohort::runtime::MissionCommand;

struct Leg {
  const char* goal;
  FormationShape shape;
  const char* name;
};
const Leg kLegs[] = {{"PP-Alpha", FormationShape::column, "column"},
                     {"PP-Bravo", FormationShape::wedge, "wedge"},
                     {"PP-Charlie", FormationShape::line, "line"}};

// Drives the course with `Agent`s on `vehicle`, `spacing_m` apart (the architecture's
// formation_spacing), checking each leg's arrival and formation: the mean station
// error of a leg under 0.4 spacings, so the leg's shape is the one kept.
template <typename Agent>
void drive_course(const char* team, cohort::sim::VehicleKind vehicle, double spacing_m) {
  const double max_error_m = 0.4 * spacing_m;
  std::vector<Agent*> agents;
  auto t = course::Team::create<Agent>(vehicle, 3, spacing_m, &agents);
  for (const auto& leg : kLegs) {
    INFO(team << " " << leg.name);
    const auto r = t->leg(leg.goal, leg.shape, 15.0, 60.0, 600.0);
    course::report(team, leg.name, r);
    REQUIRE(r.arrived);
    for (auto* a : agents) CHECK(std::string(a->state().name.view()) == "Drive");
    CHECK(r.samples > 5);
    CHECK(r.mean_station_error_m < max_error_m);
  }
  CHECK(t->simulation().metrics().obstacle_collisions == 0);
  CHECK(t->simulation().metrics().robot_collisions == 0);
  t->step_to(MissionCommand::stop, nullptr, FormationShape::line);
  t->run_for(15);
  for (auto* a : agents) CHECK(std::string(a->state().name.view()) == "Wait");
  CHECK(t->fastest_mps() < 0.05);
}

}  // namespace

TEST_CASE("one assemblage drives the course on holonomic robots under aura") {
  drive_course<cohort::generated::driver_holonomic::DriverHolonomic>("holonomic", cohort::sim::VehicleKind::holonomic,
                                                                     50.0);
}

TEST_CASE("the same assemblage drives the course on Hummers under ugv") {
  drive_course<cohort::generated::driver_hummer::DriverHummer>("hummer", cohort::sim::VehicleKind::ackermann,
                                                               25.0);
}
