// The formation robot written in CNL (robots/formation_robot.cnl) against the
// hand-written C++ controller it replaces: the same parameters, the same commands
// bit for bit, the same trajectory in the same simulated run.

#include "cohort/odl/parser.hpp"
#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "cohort/support/diagnostic.hpp"
#include "formation_robot.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

namespace {

using Generated = cohort::generated::formation_robot::FormationRobot;
using cohort::runtime::FormationRobot;
using cohort::runtime::FormationRobotConfig;

const std::string kOverlay = std::string(COHORT_MISSIONS_DIR) + "/dogleg.ovl";

std::unique_ptr<cohort::runtime::Controller> hand_written(std::uint64_t seed) {
  FormationRobotConfig config;
  config.noise.seed = seed;
  std::string error;
  auto robot = FormationRobot::create(config, &error);
  REQUIRE(robot);
  return robot;
}

std::unique_ptr<cohort::runtime::Controller> generated(std::uint64_t seed) {
  std::string error;
  auto robot = Generated::create(seed, &error);
  INFO(error);
  REQUIRE(robot);
  return robot;
}

struct Run {
  std::uint64_t hash = 0;
  double all_arrived_s = -1;
  std::uint64_t collisions = 0;
};

// The first leg of Cohort's demo mission (missions/dogleg: AA-Staging east to PP-Bend)
// across a 2 % random field, as the integration test runs it through simserver.
template <class Make>
Run run(Make make, double obstacle_coverage_percent) {
  cohort::odl::Overlay overlay;
  cohort::support::Diagnostics diagnostics;
  REQUIRE(cohort::odl::load_overlay(kOverlay, &overlay, diagnostics));
  cohort::sim::ScenarioOptions options;
  options.start = "AA-Staging";
  options.start_offset_m = cohort::sim::Vec2(0, 20);
  options.goal = "PP-Bend";
  options.obstacle_coverage_percent = obstacle_coverage_percent;
  options.min_obstacle_radius_m = 3;
  options.max_obstacle_radius_m = 15;
  options.seed = 11;
  std::string error;
  const auto config = cohort::sim::make_scenario(overlay, options, &error);
  REQUIRE(config);
  auto simulation = cohort::sim::Simulation::create(overlay, *config, &error);
  REQUIRE(simulation);
  std::vector<std::unique_ptr<cohort::runtime::Controller>> controllers;
  for (auto id : simulation->robot_ids()) controllers.push_back(make(options.seed + static_cast<std::uint64_t>(id)));
  cohort::sim::InProcessTeam team(*simulation, std::move(controllers));
  while (simulation->metrics().time_s < 400 && simulation->metrics().first_all_arrived_s < 0) team.tick();
  const auto& m = simulation->metrics();
  return {m.trajectory_hash, m.first_all_arrived_s, m.obstacle_collisions + m.robot_collisions};
}

}  // namespace

TEST_CASE("the CNL formation robot drives the demo mission's team along the hand-written robot's trajectory") {
  const Run reference = run(hand_written, 2.0);
  const Run network = run(generated, 2.0);
  REQUIRE(reference.all_arrived_s > 0);
  CHECK(network.hash == reference.hash);
  CHECK(network.all_arrived_s == reference.all_arrived_s);
  CHECK(network.collisions == reference.collisions);
}

TEST_CASE("the CNL formation robot answers to the hand-written robot's parameter keys, values and ranges") {
  auto reference = hand_written(1);
  auto network = generated(1);
  const auto a = reference->parameters().parameters();
  const auto b = network->parameters().parameters();
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(a[i].key);
    CHECK(a[i].key == b[i].key);
    CHECK(*a[i].value == *b[i].value);
    CHECK(a[i].min == b[i].min);
    CHECK(a[i].max == b[i].max);
    CHECK(a[i].units == b[i].units);
  }
  CHECK(network->name() == "formation_robot");
}

TEST_CASE("the CNL formation robot refuses a parameter change that makes its configuration invalid") {
  auto network = generated(1);
  std::string error;
  // The robot-avoidance sphere must stay larger than its minimum range.
  CHECK_FALSE(network->parameters().set("navigation_avoid_robot_sphere", 10, &error));
  CHECK(error == "avoid_robot.sphere_m = 10: must be larger than min_range_m (15)");
  CHECK(*network->parameters().get("navigation_avoid_robot_sphere") == 30);
  // An alias moves its target.
  REQUIRE(network->parameters().set("navigation_success_radius", 2.5, &error));
  CHECK(*network->parameters().get("move_to_goal_success_radius") == 2.5);
}
