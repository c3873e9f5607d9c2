#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/runtime/formation/stations.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <limits>
#include <memory>

using namespace cohort::runtime;

namespace {

std::unique_ptr<FormationRobot> make(FormationRobotConfig config = {}) {
  std::string error;
  auto robot = FormationRobot::create(config, &error);
  INFO(error);
  REQUIRE(robot);
  return robot;
}

Perception moving_to(Vec2 goal, FormationShape shape = FormationShape::none) {
  Perception p;
  p.robot_id = 0;
  p.mission.step_index = 0;
  p.mission.command = MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = goal;
  p.mission.formation = shape;
  return p;
}

// Four point robots moving at their commanded velocity, 10 Hz.
struct World {
  std::array<std::unique_ptr<FormationRobot>, 4> robots;
  std::array<Vec2, 4> position{Vec2(0, 0), Vec2(10, 40), Vec2(-30, -10), Vec2(5, -45)};
  void run(Vec2 goal, FormationShape shape, FormationReference reference, int cycles) {
    for (int c = 0; c < cycles; ++c) {
      std::array<Command, 4> commands;
      for (int i = 0; i < 4; ++i) {
        Perception p = moving_to(goal, shape);
        p.robot_id = i;
        p.mission.reference = reference;
        p.pose.position_m = position[i];
        for (int j = 0; j < 4; ++j) {
          if (j == i) continue;
          TeammateReading t;
          t.id = j;
          t.offset_m = position[j] - position[i];
          p.teammates.push_back(t);
        }
        robots[i]->step(p, commands[i]);
      }
      for (int i = 0; i < 4; ++i) position[i] += commands[i].velocity_mps * 0.1;
    }
  }
};

}  // namespace

TEST_CASE("formation robot answers to the original MissionLab robot's parameter keys") {
  auto robot = make();
  for (const char* key :
       {"base_velocity", "max_velocity", "detect_obs_range", "avoid_obstacle_sphere", "avoid_obstacle_safety_margin",
        "navigation_avoid_obstacle_gain", "navigation_move_to_goal_gain", "navigation_noise_gain",
        "navigation_formation_gain", "navigation_avoid_robot_gain", "occupy_move_to_goal_gain",
        "occupy_avoid_obstacle_gain", "move_to_goal_success_radius", "navigation_success_radius",
        "formation_spacing", "formation_saturation_length", "formation_dead_zone_radius", "formation_slop",
        "navigation_avoid_robot_sphere", "navigation_avoid_robot_min_range", "occupy_avoid_robot_sphere",
        "occupy_avoid_robot_min_range"}) {
    INFO(key);
    CHECK(robot->parameters().contains(key));
  }
  // Balch's defaults.
  CHECK(robot->parameters().get("navigation_move_to_goal_gain") == 0.8);
  CHECK(robot->parameters().get("avoid_obstacle_sphere") == 30.0);
  CHECK(robot->parameters().get("formation_spacing") == 50.0);
  CHECK(robot->parameters().get("max_velocity") == 7.0);
}

TEST_CASE("formation robot sums move-to-goal and noise by their gains and drives at base speed") {
  FormationRobotConfig config;
  config.navigation.noise = 0.0;
  auto robot = make(config);
  Command c;
  robot->step(moving_to(Vec2(100, 0)), c);
  CHECK(c.mode == CommandMode::velocity);
  CHECK(c.velocity_mps.x() == Approx(0.8 * 5.0));
  CHECK(c.velocity_mps.y() == Approx(0.0).margin(1e-12));
  std::string error;
  REQUIRE(robot->parameters().set("navigation_move_to_goal_gain", 1.2, &error));
  robot->step(moving_to(Vec2(100, 0)), c);
  CHECK(c.velocity_mps.x() == Approx(6.0));
  REQUIRE(robot->parameters().set("base_velocity", 10, &error));
  robot->step(moving_to(Vec2(100, 0)), c);
  CHECK(c.velocity_mps.x() == Approx(7.0));  // clipped to max_velocity
}

TEST_CASE("formation robot holds still on STOP and before any mission step") {
  auto robot = make();
  Command c;
  Perception p;
  robot->step(p, c);
  CHECK(c.velocity_mps == Vec2::Zero());
  p = moving_to(Vec2(100, 0));
  p.mission.command = MissionCommand::stop;
  robot->step(p, c);
  CHECK(c.velocity_mps == Vec2::Zero());
}

TEST_CASE("formation robot refuses invalid configurations and parameter changes") {
  FormationRobotConfig config;
  config.avoid_obstacle.sphere_m = -1;
  std::string error;
  CHECK_FALSE(FormationRobot::create(config, &error));
  CHECK(error == "avoid_static_obstacle.sphere_m = -1: must be > 0");
  config = FormationRobotConfig{};
  config.navigation.formation = -0.5;
  CHECK_FALSE(FormationRobot::create(config, &error));
  CHECK(error == "formation_robot.navigation_formation_gain = -0.5: must be >= 0");
  auto robot = make();
  CHECK_FALSE(robot->parameters().set("navigation_avoid_robot_min_range", 40, &error));
  CHECK(error == "avoid_robot.sphere_m = 30: must be larger than min_range_m (40)");
  CHECK(robot->parameters().get("navigation_avoid_robot_min_range") == 15.0);
}

TEST_CASE("formation robot never commands NaN or infinity for degenerate perceptions") {
  auto robot = make();
  Command c;
  Perception p = moving_to(Vec2(0, 0), FormationShape::wedge);  // at the goal
  p.obstacles.push_back({Vec2(0, 0), 3.0});                     // on top of an obstacle
  p.obstacles.push_back({Vec2(0.5, 0), 3.0});
  TeammateReading same_place;
  same_place.id = 1;
  p.teammates.push_back(same_place);  // a teammate at the robot's own position
  robot->step(p, c);
  CHECK(is_finite(c.velocity_mps));
  CHECK(c.velocity_mps.norm() <= 7.0 + 1e-9);
  // A lone robot in formation, a NaN goal, a NaN teammate.
  Perception lone = moving_to(Vec2(std::numeric_limits<double>::quiet_NaN(), 0), FormationShape::diamond);
  robot->step(lone, c);
  CHECK(is_finite(c.velocity_mps));
  TeammateReading bad;
  bad.id = 2;
  bad.offset_m = Vec2(std::numeric_limits<double>::infinity(), 0);
  lone.teammates.push_back(bad);
  robot->step(lone, c);
  CHECK(is_finite(c.velocity_mps));
}

TEST_CASE("four formation robots settle into a diamond around the unit centre by every reference") {
  for (auto reference : {FormationReference::unit_center, FormationReference::leader, FormationReference::neighbor}) {
    INFO(to_string(reference));
    World w;
    for (int i = 0; i < 4; ++i) {
      FormationRobotConfig config;
      config.noise.seed = 100 + static_cast<std::uint64_t>(i);
      w.robots[i] = make(config);
    }
    // Goal far away to the east: the robots travel, and keep the formation.
    w.run(Vec2(5000, 0), FormationShape::diamond, reference, 400);
    // Each follower is within the controlled zone (25 m) of its station in a diamond
    // travelling east; the front robot (index 0) leads.
    for (int i = 1; i < 4; ++i) {
      const Vec2 rel = w.position[i] - w.position[0];
      const Vec2 want = station_offset(FormationShape::diamond, 4, i, 50) -
                        station_offset(FormationShape::diamond, 4, 0, 50);
      INFO("robot " << i << " at " << rel.transpose() << " want " << want.transpose());
      CHECK((rel - want).norm() < 25.0);
    }
  }
}
