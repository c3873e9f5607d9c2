// Simulator throughput, in-process, every behavior on: robot-steps (one robot's
// sense + controller step, with the physics that goes with it) per wall second, for
// 10, 100, 1,000 and 10,000 formation robots on a 2 % obstacle field. The team is in
// units of 4 (wedge), each unit moving to its own goal across the field; the area
// grows with the team so the density stays the same. Control at 10 Hz, physics at
// 20 Hz. Target (issue 3): 10,000 robots at least 2x faster than real time, and the
// cost per robot-step within 1.5x from 100 to 10,000 robots.
//
// Every size is timed over the same stretch of the mission: one benchmark iteration
// (the Time column) is a fresh team, built untimed, run for kWindowTicks control
// ticks after a short warm-up, while every unit is still on its way (the smallest
// team's units are 42 s from their goals). Timing each size for as many ticks as fit
// the benchmark's minimum time would compare minutes of a small team's mission, much
// of it arrived and stopped, with seconds of a large team's.

#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/simulation.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace cohort;
using namespace cohort::sim;

namespace {

constexpr double kSpacePerRobotM2 = 1600.0;  // 40 m x 40 m per robot
constexpr int kUnit = 4;
constexpr int kWarmTicks = 5;
constexpr int kWindowTicks = 100;  // 10 s of simulated time

std::unique_ptr<Simulation> make_team(int n, std::string* error) {
  const double side = std::sqrt(kSpacePerRobotM2 * n) + 200.0;
  odl::Overlay overlay;
  overlay.file = "bench";
  overlay.mission_area = Vec2(side, side);
  SimulationConfig c;
  c.sensor.obstacle_range_m = 40;
  c.sensor.object_range_m = 40;
  c.sensor.teammate_range_m = 40;
  c.formation.spacing_m = 12;
  // Units on a grid, each unit abreast at 8 m, heading across the area.
  const int units = (n + kUnit - 1) / kUnit;
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(units))));
  const double pitch = (side - 200.0) / per_row;
  std::vector<Vec2> unit_centre;
  for (int u = 0; u < units; ++u)
    unit_centre.push_back(Vec2(100.0 + pitch * (0.5 + u % per_row), 100.0 + pitch * (0.5 + u / per_row)));
  for (int i = 0; i < n; ++i) {
    RobotSpec r;
    r.id = i;
    r.radius_m = 0.5;
    r.holonomic.max_speed_mps = 2.0;
    r.holonomic.max_accel_mps2 = 4.0;
    r.start = {unit_centre[static_cast<std::size_t>(i / kUnit)] + Vec2(0, 8.0 * (i % kUnit) - 12.0), 0.0};
    c.robots.push_back(r);
    c.robot_units.push_back(i / kUnit);
  }
  ObstacleFieldSpec field;
  field.area_max_m = Vec2(side, side);
  field.coverage_percent = 2.0;
  field.min_radius_m = 1.0;
  field.max_radius_m = 4.0;
  field.seed = 5052;
  for (const auto& centre : unit_centre) field.keep_clear.push_back({centre, 20.0});
  c.obstacle_field = field;
  c.record_every_ticks = 50;
  auto sim = Simulation::create(overlay, c, error);
  if (!sim) return nullptr;
  for (int i = 0; i < n; ++i) {
    runtime::MissionStep m;
    m.step_index = 0;
    m.command = runtime::MissionCommand::moveto;
    m.has_goal = true;
    const Vec2 centre = unit_centre[static_cast<std::size_t>(i / kUnit)];
    // Half the field's width east, wrapping round: every unit has as far to go. (The
    // goal used to be shifted by side / 2 + 100 m, a whole field width at 100 robots:
    // those teams started on their goals and stood still.)
    const double width_m = side - 200.0;
    m.goal_m = Vec2(100.0 + std::fmod(centre.x() - 100.0 + width_m / 2, width_m), centre.y());
    m.formation = runtime::FormationShape::wedge;
    for (int j = (i / kUnit) * kUnit; j < std::min(n, (i / kUnit + 1) * kUnit); ++j) m.unit_members.push_back(j);
    sim->set_mission(i, m);
  }
  return sim;
}

std::vector<std::unique_ptr<runtime::Controller>> make_controllers(int n, std::string* error) {
  std::vector<std::unique_ptr<runtime::Controller>> controllers;
  for (int i = 0; i < n; ++i) {
    runtime::FormationRobotConfig robot;
    robot.drive.base_speed_mps = 1.5;
    robot.drive.max_speed_mps = 2.0;
    robot.detect_obstacle_range_m = 10;
    robot.avoid_obstacle = {5.0, 1.0, false};
    robot.navigation_avoid_robot = {6.0, 1.5};
    robot.formation.spacing_m = 12;
    robot.noise.seed = static_cast<std::uint64_t>(i);
    controllers.push_back(runtime::FormationRobot::create(robot, error));
  }
  return controllers;
}

void BM_SimulatorInProcess(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string error;
  std::uint64_t ticks = 0;
  double obstacles = 0, collisions = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto sim = make_team(n, &error);
    if (!sim) {
      state.SkipWithError(error.c_str());
      return;
    }
    auto team = std::make_unique<InProcessTeam>(*sim, make_controllers(n, &error));
    for (int warm = 0; warm < kWarmTicks; ++warm) team->tick();
    state.ResumeTiming();
    for (int t = 0; t < kWindowTicks; ++t) team->tick();
    state.PauseTiming();
    ticks += kWindowTicks;
    obstacles = static_cast<double>(sim->state().obstacles.size());
    collisions = static_cast<double>(sim->metrics().robot_collisions + sim->metrics().obstacle_collisions);
    team.reset();  // before the simulation it drives
    sim.reset();
    state.ResumeTiming();
  }
  const double robot_steps = static_cast<double>(ticks) * n;
  state.counters["robot_steps_per_s"] = benchmark::Counter(robot_steps, benchmark::Counter::kIsRate);
  state.counters["ns_per_robot_step"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  // Simulated seconds per wall second: a tick is 0.1 s of simulated time.
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(ticks) * 0.1, benchmark::Counter::kIsRate);
  state.counters["obstacles"] = obstacles;
  state.counters["collisions"] = collisions;
}
BENCHMARK(BM_SimulatorInProcess)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
