// The formation scouts (examples/scouts/scouts.cdl, compiled CDL -> CNL -> C++ in
// the build) following a console's mission steps in the simulator: MOVETO in wedge,
// OCCUPY, STOP, MOVETO in line at a set SPEED, TELOP.

#include "cohort/runtime/diagnostic.hpp"
#include "cohort/sim/odl/parser.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "scouts.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace {

using cohort::runtime::FormationShape;
using cohort::runtime::MissionCommand;
using cohort::runtime::MissionStep;
using cohort::sim::Vec2;
using Scout = cohort::generated::scout::Scout;

struct Team {
  cohort::sim::odl::Overlay overlay;
  std::unique_ptr<cohort::sim::Simulation> simulation;
  std::unique_ptr<cohort::sim::InProcessTeam> team;
  std::vector<Scout*> scouts;
  int step_index = 0;

  Team() {
    cohort::runtime::Diagnostics diagnostics;
    REQUIRE(cohort::sim::odl::load_overlay(std::string(COHORT_EXAMPLES_TESTDATA) + "/scouts_course.ovl", &overlay,
                                           diagnostics));
    cohort::sim::ScenarioOptions options;
    options.start = "PP-Start";
    options.goal = "PP-Ridge";
    options.seed = 3;
    std::string error;
    const auto config = cohort::sim::make_scenario(overlay, options, &error);
    REQUIRE(config);
    simulation = cohort::sim::Simulation::create(overlay, *config, &error);
    REQUIRE(simulation);
    std::vector<std::unique_ptr<cohort::runtime::Controller>> controllers;
    for (auto id : simulation->robot_ids()) {
      auto scout = Scout::create(options.seed + static_cast<std::uint64_t>(id), &error);
      INFO(error);
      REQUIRE(scout);
      scouts.push_back(scout.get());
      controllers.push_back(std::move(scout));
    }
    team = std::make_unique<cohort::sim::InProcessTeam>(*simulation, std::move(controllers));
  }

  Vec2 point(const char* name) const { return *cohort::sim::find_point(overlay, name); }

  void command(MissionCommand c, const char* goal = nullptr, FormationShape shape = FormationShape::wedge,
               double speed_mps = 0) {
    MissionStep m;
    m.step_index = ++step_index;
    m.command = c;
    m.has_goal = goal != nullptr;
    if (goal != nullptr) m.goal_m = point(goal);
    m.formation = shape;
    m.speed_mps = speed_mps;
    for (auto id : simulation->robot_ids()) m.unit_members.push_back(id);
    for (auto id : simulation->robot_ids()) simulation->set_mission(id, m);
  }

  Vec2 position(std::int32_t id) const {
    for (const auto& r : simulation->state().robots)
      if (r.id == id) return r.pose.position_m;
    return Vec2::Zero();
  }
  Vec2 centre() const {
    Vec2 sum = Vec2::Zero();
    for (auto id : simulation->robot_ids()) sum += position(id);
    return sum / static_cast<double>(simulation->robot_ids().size());
  }
  // Runs until the unit's centre is within `radius_m` of `goal` (false after `limit_s`).
  bool run_until_near(const char* goal, double radius_m, double limit_s) {
    const double end = simulation->metrics().time_s + limit_s;
    while (simulation->metrics().time_s < end) {
      team->tick();
      if ((centre() - point(goal)).norm() < radius_m) return true;
    }
    return false;
  }
  void run_for(double seconds) {
    const double end = simulation->metrics().time_s + seconds;
    while (simulation->metrics().time_s < end) team->tick();
  }
  std::string state(std::size_t i) const { return std::string(scouts[i]->state().name.view()); }
  double fastest_mps() const {
    double v = 0;
    for (const auto& r : simulation->state().robots) v = std::max(v, r.velocity_mps.norm());
    return v;
  }
};

}  // namespace

TEST_CASE("the scouts follow MOVETO, OCCUPY, STOP, MOVETO at a set speed in line, and TELOP") {
  Team t;
  // MOVETO Ridge in wedge, around the obstacles.
  t.command(MissionCommand::moveto, "PP-Ridge");
  REQUIRE(t.run_until_near("PP-Ridge", 20, 300));
  for (std::size_t i = 0; i < t.scouts.size(); ++i) CHECK(t.state(i) == "Move");
  // In formation on the way and at the goal: every scout within the controlled zone
  // of maintain-formation (dead zone 5 m + saturation 20 m) of its station.
  CHECK(t.simulation->metrics().mean_formation_error_m < 25.0);
  CHECK(t.simulation->metrics().obstacle_collisions == 0);
  CHECK(t.simulation->metrics().robot_collisions == 0);

  // OCCUPY Hill: the team goes there and holds it.
  t.command(MissionCommand::occupy, "PP-Hill");
  REQUIRE(t.run_until_near("PP-Hill", 20, 300));
  for (std::size_t i = 0; i < t.scouts.size(); ++i) CHECK(t.state(i) == "Hold");
  t.run_for(30);
  CHECK((t.centre() - t.point("PP-Hill")).norm() < 20);

  // STOP: the scouts stand still.
  t.command(MissionCommand::stop);
  t.run_for(5);
  for (std::size_t i = 0; i < t.scouts.size(); ++i) CHECK(t.state(i) == "Wait");
  CHECK(t.fastest_mps() < 0.05);
  const Vec2 stopped = t.centre();
  t.run_for(10);
  CHECK((t.centre() - stopped).norm() < 0.5);

  // MOVETO Home in line at SPEED 2: nobody faster than the step's speed (noise and
  // avoidance add to the sum, the drive clips it to max_velocity only, so allow the
  // base speed times the sum's length: well under the 5 m/s base).
  t.command(MissionCommand::moveto, "PP-Home", FormationShape::line, 2.0);
  double fastest = 0;
  const double end = t.simulation->metrics().time_s + 600;
  bool arrived = false;
  while (t.simulation->metrics().time_s < end && !arrived) {
    t.team->tick();
    fastest = std::max(fastest, t.fastest_mps());
    arrived = (t.centre() - t.point("PP-Home")).norm() < 20;
  }
  REQUIRE(arrived);
  // In formation over both moving legs (wedge, then line): the simulator measures each
  // robot against its station in the step's own shape while the unit moves.
  CHECK(t.simulation->metrics().mean_formation_error_m < 25.0);
  CHECK(t.simulation->metrics().obstacle_collisions == 0);
  CHECK(fastest < 4.0);
  CHECK(fastest > 1.0);

  // TELOP: the operator's joystick drives the team east.
  t.command(MissionCommand::telop);
  t.simulation->set_teleautonomy({true, Vec2(1, 0)});
  const Vec2 before = t.centre();
  t.run_for(10);
  CHECK(t.centre().x() - before.x() > 10);
  CHECK(std::abs(t.centre().y() - before.y()) < 10);
}
