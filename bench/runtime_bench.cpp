// Per-step cost of the runtime's two control steps (issue targets: <= 2 us each on
// the project's 2-core machine):
//  - one AuRA control step with all six schemas (move-to-goal, avoid-static-obstacle,
//    avoid-robot, maintain-formation, noise, teleautonomy), 50 obstacles and 10
//    teammates in view;
//  - one UGV arbitration step: 30 steering arcs, 6 voting behaviors.

#include "cohort/runtime/controllers/formation_robot.hpp"
#include "crowded_perception.hpp"
#include "cohort/runtime/rng.hpp"
#include "cohort/runtime/ugv/avoid_obstacles_steer.hpp"
#include "cohort/runtime/ugv/goal_speed.hpp"
#include "cohort/runtime/ugv/maintain_formation_speed.hpp"
#include "cohort/runtime/ugv/maintain_formation_steer.hpp"
#include "cohort/runtime/ugv/obstacle_speed.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/steer_to_goal.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <string>

using namespace cohort::runtime;

namespace {

void BM_AuraStepSixSchemas50Obstacles10Teammates(benchmark::State& state) {
  FormationRobotConfig config;
  config.detect_obstacle_range_m = 100;  // all 50 in view
  std::string error;
  auto robot = FormationRobot::create(config, &error);
  const Perception p = cohort::bench::crowded_perception();
  Command c;
  for (auto _ : state) {
    robot->step(p, c);
    benchmark::DoNotOptimize(c.velocity_mps);
  }
  state.counters["obstacles"] = static_cast<double>(p.obstacles.size());
  state.counters["teammates"] = static_cast<double>(p.teammates.size());
}
BENCHMARK(BM_AuraStepSixSchemas50Obstacles10Teammates);

// One UGV arbitration step: 30 arcs, six voting behaviors (three on steering, three
// on speed), 10 obstacles in view, both arbiters deciding.
void BM_UgvArbitrationStep30Arcs6Behaviors(benchmark::State& state) {
  using namespace cohort::runtime::ugv;
  std::string error;
  auto turn = TurnArbiter::create(TurnArbiterConfig{}, &error);
  auto speed = SpeedArbiter::create(SpeedArbiterConfig{}, &error);
  Rng rng(7);
  const Pose2 robot{Vec2(100, 100), 0.3};
  std::array<ObstacleReading, 10> obstacles;
  for (auto& o : obstacles) o = {Vec2(rng.uniform(5, 40), rng.uniform(-20, 20)), rng.uniform(0.5, 2.0)};
  const Vec2 goal(400, 180);
  FormationSteerInput steer_in{robot, Vec2(110, 92), 0.25, 3.0};
  FormationSpeedInput speed_in{robot, 3.0, Vec2(110, 92), 0.25, 3.0};
  const FormationSteerConfig steer_config;
  const FormationSpeedConfig speed_config;
  const SteerToGoalConfig goal_steer;
  const AvoidObstaclesSteerConfig avoid;
  const GoalSpeedConfig goal_speed_config;
  const ObstacleSpeedConfig obstacle_speed_config;
  for (auto _ : state) {
    turn->clear();
    speed->clear();
    maintain_formation_steer(steer_config, steer_in, *turn);
    steer_to_goal(goal_steer, robot, goal, *turn);
    avoid_obstacles_steer(avoid, robot, obstacles, *turn);
    const TurnDecision d = turn->decide();
    maintain_formation_speed(speed_config, speed_in, *speed);
    goal_speed(goal_speed_config, robot.position_m, goal, *speed);
    obstacle_speed(obstacle_speed_config, robot, d.steer_rad, obstacles, *speed);
    const SpeedDecision v = speed->decide();
    benchmark::DoNotOptimize(d.steer_rad);
    benchmark::DoNotOptimize(v.speed_mps);
  }
  state.counters["arcs"] = static_cast<double>(turn->arcs().count());
}
BENCHMARK(BM_UgvArbitrationStep30Arcs6Behaviors);

}  // namespace
