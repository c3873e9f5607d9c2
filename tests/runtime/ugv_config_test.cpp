// Every UGV configuration is checked before use, with a message naming the parameter.
#include "cohort/runtime/ugv/avoid_obstacles_steer.hpp"
#include "cohort/runtime/ugv/goal_speed.hpp"
#include "cohort/runtime/ugv/hold_steer.hpp"
#include "cohort/runtime/ugv/maintain_formation_speed.hpp"
#include "cohort/runtime/ugv/maintain_formation_steer.hpp"
#include "cohort/runtime/ugv/obstacle_speed.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/steer_to_goal.hpp"
#include "cohort/runtime/ugv/steering_arcs.hpp"
#include "cohort/runtime/ugv/swept_path.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <string>

using namespace cohort::runtime::ugv;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename Config>
std::string error_of(const Config& config) {
  std::string error;
  if (validate(config, &error)) return "(valid)";
  return error;
}

}  // namespace

TEST_CASE("every UGV default configuration is valid") {
  CHECK(error_of(SteeringArcsConfig{}) == "(valid)");
  CHECK(error_of(TurnArbiterConfig{}) == "(valid)");
  CHECK(error_of(SpeedArbiterConfig{}) == "(valid)");
  CHECK(error_of(FormationSpeedConfig{}) == "(valid)");
  CHECK(error_of(FormationSteerConfig{}) == "(valid)");
  CHECK(error_of(SteerToGoalConfig{}) == "(valid)");
  CHECK(error_of(AvoidObstaclesSteerConfig{}) == "(valid)");
  CHECK(error_of(GoalSpeedConfig{}) == "(valid)");
  CHECK(error_of(ObstacleSpeedConfig{}) == "(valid)");
  CHECK(error_of(VehicleGeometry{}) == "(valid)");
  CHECK(error_of(HoldSteerConfig{}) == "(valid)");
  CHECK(validate(TurnArbiterConfig{}, nullptr));
  CHECK_FALSE(validate(TurnArbiterConfig{1}, nullptr));  // a null error pointer is fine
}

TEST_CASE("turn arbiter refuses fewer than 2 or more than 64 arcs") {
  CHECK(error_of(TurnArbiterConfig{1}) == "turn_arbiter.arc_count = 1: must be >= 2");
  CHECK(error_of(TurnArbiterConfig{-3}) == "turn_arbiter.arc_count = -3: must be >= 2");
  CHECK(error_of(TurnArbiterConfig{65}) == "turn_arbiter.arc_count = 65: must be <= 64");
  CHECK(error_of(TurnArbiterConfig{2}) == "(valid)");
  CHECK(error_of(TurnArbiterConfig{64}) == "(valid)");
  CHECK(error_of(SteeringArcsConfig{1}) == "steering_arcs.arc_count = 1: must be >= 2");
}

TEST_CASE("turn arbiter refuses a steering limit outside (0, pi/2) and negative smoothing") {
  CHECK(error_of(TurnArbiterConfig{30, 0.0}) == "turn_arbiter.max_steer_rad = 0: must be > 0");
  CHECK(error_of(TurnArbiterConfig{30, -0.5}) == "turn_arbiter.max_steer_rad = -0.5: must be > 0");
  CHECK(error_of(TurnArbiterConfig{30, 1.6}) == "turn_arbiter.max_steer_rad = 1.6: must be < pi/2 (1.5708)");
  CHECK(error_of(TurnArbiterConfig{30, kNaN}) == "turn_arbiter.max_steer_rad = nan: must be > 0");
  CHECK(error_of(TurnArbiterConfig{30, 0.5, -1.0}) == "turn_arbiter.smoothing_sigma_arcs = -1: must be >= 0");
  CHECK(error_of(TurnArbiterConfig{30, 0.5, 0.0}) == "(valid)");
  std::string error;
  CHECK_FALSE(TurnArbiter::create(TurnArbiterConfig{1}, &error));
  CHECK(error == "turn_arbiter.arc_count = 1: must be >= 2");
}

TEST_CASE("speed arbiter refuses a max speed that is not positive") {
  CHECK(error_of(SpeedArbiterConfig{0.0}) == "speed_arbiter.max_speed_mps = 0: must be > 0");
  CHECK(error_of(SpeedArbiterConfig{-2.0}) == "speed_arbiter.max_speed_mps = -2: must be > 0");
  std::string error;
  CHECK_FALSE(SpeedArbiter::create({0.0}, &error));
  CHECK(error == "speed_arbiter.max_speed_mps = 0: must be > 0");
}

TEST_CASE("formation speed refuses a dead zone not smaller than the controlled zone") {
  CHECK(error_of(FormationSpeedConfig{30.0, 10.0}) ==
        "maintain_formation_speed.controlled_zone_m = 10: must be larger than dead_zone_m (30)");
  CHECK(error_of(FormationSpeedConfig{10.0, 10.0}) ==
        "maintain_formation_speed.controlled_zone_m = 10: must be larger than dead_zone_m (10)");
  CHECK(error_of(FormationSpeedConfig{-1.0, 10.0}) == "maintain_formation_speed.dead_zone_m = -1: must be >= 0");
  CHECK(error_of(FormationSpeedConfig{1.0, 10.0, -2.0}) ==
        "maintain_formation_speed.speed_gain_mps = -2: must be >= 0");
  CHECK(error_of(FormationSpeedConfig{0.0, 0.001}) == "(valid)");
}

TEST_CASE("formation steer refuses bad zones, thresholds, weights and sigmas") {
  CHECK(error_of(FormationSteerConfig{8.0, 2.0}) ==
        "maintain_formation_steer.controlled_zone_m = 2: must be larger than dead_zone_m (8)");
  CHECK(error_of(FormationSteerConfig{-0.5}) == "maintain_formation_steer.dead_zone_m = -0.5: must be >= 0");
  CHECK(error_of(FormationSteerConfig{1.0, 8.0, -0.1}) ==
        "maintain_formation_steer.stopped_speed_mps = -0.1: must be >= 0");
  CHECK(error_of(FormationSteerConfig{1.0, 8.0, 0.05, kNaN}) == "maintain_formation_steer.weight = nan: must be >= 0");
  CHECK(error_of(FormationSteerConfig{1.0, 8.0, 0.05, 1.0, -0.1}) ==
        "maintain_formation_steer.sigma_rad = -0.1: must be >= 0");
}

TEST_CASE("steer-to-goal refuses a negative weight or sigma") {
  CHECK(error_of(SteerToGoalConfig{-1.0}) == "steer_to_goal.weight = -1: must be >= 0");
  CHECK(error_of(SteerToGoalConfig{1.0, -0.2}) == "steer_to_goal.sigma_rad = -0.2: must be >= 0");
}

TEST_CASE("hold-steer refuses a negative weight or sigma") {
  CHECK(error_of(HoldSteerConfig{-0.3}) == "hold_steer.weight = -0.3: must be >= 0");
  CHECK(error_of(HoldSteerConfig{0.3, -1.0}) == "hold_steer.sigma_rad = -1: must be >= 0");
}

TEST_CASE("avoid-obstacles-steer refuses a bad vehicle, margin, lookahead or weight") {
  AvoidObstaclesSteerConfig c;
  c.vehicle.wheelbase_m = 0.0;
  CHECK(error_of(c) == "avoid_obstacles_steer.vehicle.wheelbase_m = 0: must be > 0");
  c = {};
  c.vehicle.half_width_m = -1.0;
  CHECK(error_of(c) == "avoid_obstacles_steer.vehicle.half_width_m = -1: must be >= 0");
  c = {};
  c.margin_m = -0.5;
  CHECK(error_of(c) == "avoid_obstacles_steer.margin_m = -0.5: must be >= 0");
  c = {};
  c.lookahead_m = 0.0;
  CHECK(error_of(c) == "avoid_obstacles_steer.lookahead_m = 0: must be > 0");
  c = {};
  c.weight = -2.0;
  CHECK(error_of(c) == "avoid_obstacles_steer.weight = -2: must be >= 0");
  CHECK(error_of(VehicleGeometry{-3.3}) == "vehicle.wheelbase_m = -3.3: must be > 0");
}

TEST_CASE("goal-speed refuses a slow-down radius not larger than the success radius") {
  CHECK(error_of(GoalSpeedConfig{3.0, 2.0, 2.0}) ==
        "goal_speed.slow_down_radius_m = 2: must be larger than success_radius_m (2)");
  CHECK(error_of(GoalSpeedConfig{3.0, 10.0, 0.0}) == "goal_speed.success_radius_m = 0: must be > 0");
  CHECK(error_of(GoalSpeedConfig{3.0, 10.0, -1.0}) == "goal_speed.success_radius_m = -1: must be > 0");
  CHECK(error_of(GoalSpeedConfig{-3.0}) == "goal_speed.cruise_speed_mps = -3: must be >= 0");
}

TEST_CASE("obstacle-speed refuses a caution distance not larger than the stop distance") {
  ObstacleSpeedConfig c;
  c.caution_distance_m = 3.0;
  CHECK(error_of(c) == "obstacle_speed.caution_distance_m = 3: must be larger than stop_distance_m (3)");
  c = {};
  c.stop_distance_m = -1.0;
  CHECK(error_of(c) == "obstacle_speed.stop_distance_m = -1: must be >= 0");
  c = {};
  c.margin_m = -0.1;
  CHECK(error_of(c) == "obstacle_speed.margin_m = -0.1: must be >= 0");
  c = {};
  c.vehicle.wheelbase_m = kNaN;
  CHECK(error_of(c) == "obstacle_speed.vehicle.wheelbase_m = nan: must be > 0");
}
