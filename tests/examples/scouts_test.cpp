// The formation scouts (robots/scouts.cdl, compiled CDL -> CNL -> C++ in
// the build) following a console's mission steps in the simulator: MOVETO in wedge,
// OCCUPY, STOP, MOVETO in line at a set SPEED, TELOP; a lone scout's speed in open
// space under a step's SPEED; a scout hosted on LCM reporting its state and step.

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/odl/find_point.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/robot_host.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "cohort/support/diagnostic.hpp"
#include "scouts.hpp"

#include "cohort/lcmt_robot_status.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using cohort::runtime::FormationShape;
using cohort::runtime::MissionCommand;
using cohort::runtime::MissionStep;
using cohort::sim::Vec2;
using Scout = cohort::generated::scout::Scout;

struct Team {
  cohort::odl::Overlay overlay;
  std::unique_ptr<cohort::sim::Simulation> simulation;
  std::unique_ptr<cohort::sim::InProcessTeam> team;
  std::vector<Scout*> scouts;
  int step_index = 0;

  Team() {
    cohort::support::Diagnostics diagnostics;
    REQUIRE(cohort::odl::load_overlay(std::string(COHORT_EXAMPLES_TESTDATA) + "/scouts_course.ovl", &overlay,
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

  Vec2 point(const char* name) const { return *cohort::odl::find_point(overlay, name); }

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

namespace {

// One scout in open space (no obstacles, no teammates), sent 800 m east by a MOVETO
// whose SPEED is `step_speed_mps` (0: none). With `unit_sum` its navigation gains are
// the corpus's slow robots' (move-to-goal 1, noise 0), so the vector sum has length 1
// and the robot's speed is the drive's speed itself. Returns the mean speed over 20 s,
// after 5 s to get going.
double open_space_speed_mps(double step_speed_mps, bool unit_sum) {
  cohort::odl::Overlay overlay;
  overlay.file = "open.ovl";
  overlay.mission_area = Vec2(1000, 1000);
  cohort::odl::Measure a;
  a.kind = cohort::odl::MeasureKind::pp;
  a.name = "West";
  a.points = {Vec2(100, 500)};
  cohort::odl::Measure b = a;
  b.name = "East";
  b.points = {Vec2(900, 500)};
  overlay.measures = {a, b};
  cohort::sim::ScenarioOptions options;
  options.robots = 1;
  options.start = "PP-West";
  options.goal = "PP-East";
  options.seed = 5;
  std::string error;
  const auto config = cohort::sim::make_scenario(overlay, options, &error);
  INFO(error);
  REQUIRE(config);
  auto simulation = cohort::sim::Simulation::create(overlay, *config, &error);
  INFO(error);
  REQUIRE(simulation);
  auto scout = Scout::create(options.seed, &error);
  INFO(error);
  REQUIRE(scout);
  if (unit_sum) {
    REQUIRE(scout->parameters().set("navigation_move_to_goal_gain", 1.0, &error));
    REQUIRE(scout->parameters().set("navigation_noise_gain", 0.0, &error));
  }
  std::vector<std::unique_ptr<cohort::runtime::Controller>> controllers;
  controllers.push_back(std::move(scout));
  cohort::sim::InProcessTeam team(*simulation, std::move(controllers));
  MissionStep m;
  m.step_index = 1;
  m.command = MissionCommand::moveto;
  m.has_goal = true;
  m.goal_m = Vec2(900, 500);
  m.formation = FormationShape::none;
  m.speed_mps = step_speed_mps;
  m.unit_members.push_back(simulation->robot_ids()[0]);
  simulation->set_mission(simulation->robot_ids()[0], m);
  auto x = [&] { return simulation->state().robots[0].pose.position_m.x(); };
  while (simulation->metrics().time_s < 5.0) team.tick();
  const double x0 = x(), t0 = simulation->metrics().time_s;
  while (simulation->metrics().time_s < t0 + 20.0) team.tick();
  const double speed = (x() - x0) / (simulation->metrics().time_s - t0);
  std::printf("scout in open space, step SPEED %.1f m/s, %s: %.3f m/s\n", step_speed_mps,
              unit_sum ? "unit sum" : "Balch's gains", speed);
  return speed;
}

}  // namespace

TEST_CASE("a scout drives at the step's SPEED in place of base_velocity, up to max_velocity") {
  // base_velocity 5 m/s without a SPEED; the step's 2 m/s with one; 10 m/s is clipped
  // to max_velocity, 7 m/s.
  CHECK(open_space_speed_mps(0.0, true) == Approx(5.0).epsilon(0.01));
  CHECK(open_space_speed_mps(2.0, true) == Approx(2.0).epsilon(0.01));
  CHECK(open_space_speed_mps(10.0, true) == Approx(7.0).epsilon(0.01));
  // With Balch's gains the sum is move-to-goal's 0.8 plus a little noise: SPEED is the
  // speed for a unit-length sum, so about 0.8 * 2 m/s.
  CHECK(open_space_speed_mps(2.0, false) == Approx(1.6).margin(0.15));
}

TEST_CASE("a scout hosted on LCM reports its position, its mission step and its FSA state in its status") {
  ::lcm::LCM bus{"memq://"};
  std::string error;
  auto scout = Scout::create(2, &error);
  REQUIRE(scout);
  cohort::runtime::lcm::RobotHostConfig config;
  config.id = 2;
  config.shared_lcm = &bus;
  config.status_period_s = 0;  // sent by hand below
  auto host = cohort::runtime::lcm::RobotHost::create(*scout, config, &error);
  INFO(error);
  REQUIRE(host);
  struct Watch {
    std::vector<cohort::lcmt_robot_status> statuses;
    void on(const ::lcm::ReceiveBuffer*, const std::string&, const cohort::lcmt_robot_status* m) { statuses.push_back(*m); }
  } watch;
  bus.subscribe(cohort::lcmtypes::robot_channel(2, cohort::lcmtypes::RobotChannel::status), &Watch::on, &watch);

  cohort::runtime::Perception p;
  p.robot_id = 2;
  p.pose.position_m = Vec2(40, 60);
  p.mission.step_index = 3;
  p.mission.step_label = "2b";
  p.mission.command = MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(400, 60);
  p.mission.unit_members.push_back(2);
  // Two steps: the first sees the MOVETO, after which the fsa is in Move.
  cohort::lcmt_perception message;
  for (const double t : {12.4, 12.5}) {
    p.time_s = t;
    cohort::runtime::lcm::to_message(p, message);
    ++message.tick;  // a new tick each time, as the simulator's
    bus.publish(cohort::lcmtypes::robot_channel(2, cohort::lcmtypes::RobotChannel::perception), &message);
    host->spin_once(0);
  }
  host->publish_status();
  while (bus.handleTimeout(0) > 0) {
  }
  REQUIRE(watch.statuses.size() == 1);
  const auto& s = watch.statuses[0];
  CHECK(s.fsa_state_name == "Move");
  CHECK(s.fsa_state == 1);
  CHECK(s.mission_step_index == 3);
  CHECK(s.mission_step_label == "2b");
  CHECK(s.pose.position_m.x == 40.0);
  CHECK(s.pose.position_m.y == 60.0);
  CHECK(s.perception_time_s == 12.5);
  // The behaviors Move runs, with their gains: what the console shows.
  const std::vector<std::string> move{"move_to_goal", "avoid_obstacles", "avoid_robots", "maintain_formation",
                                      "noise",        "avoid_past",      "teleautonomy"};
  CHECK(s.active_behaviors == move);
  CHECK(s.active_gains == std::vector<double>{0.8, 1.5, 2.0, 1.0, 0.1, 3.0, 1.0});
  CHECK(s.num_active_behaviors == 7);
  // A gain moved by a slider is the one reported at the next step.
  REQUIRE(scout->parameters().set("navigation_move_to_goal_gain", 0.25, &error));
  p.time_s = 12.6;
  cohort::runtime::lcm::to_message(p, message);
  ++message.tick;
  bus.publish(cohort::lcmtypes::robot_channel(2, cohort::lcmtypes::RobotChannel::perception), &message);
  host->spin_once(0);
  host->publish_status();
  while (bus.handleTimeout(0) > 0) {
  }
  REQUIRE(watch.statuses.size() == 2);
  CHECK(watch.statuses[1].active_gains[0] == 0.25);
}
