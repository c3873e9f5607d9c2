// formation_run: four formation robots (Balch's mlab-2.0-robot, built from the runtime)
// cross a small obstacle field in wedge, then come back in column, on the fixed-rate
// executive under a manual clock. Each robot is a point that moves at its commanded
// velocity (a holonomic lab robot); the world here is a dozen lines, the simulator
// proper is sim/.
//
// Usage: formation_run [--seed N] [--quiet]

#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/runtime/exec/executive.hpp"
#include "cohort/runtime/exec/manual_clock.hpp"
#include "cohort/runtime/formation/stations.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace cohort::runtime;

namespace {

constexpr double kRateHz = 10.0;
constexpr double kSensorRangeM = 60.0;
constexpr int kRobots = 4;

struct Step {
  const char* label;
  MissionCommand command;
  Vec2 goal_m;
  FormationShape formation;
};

const std::array<Step, 3> kMission{{
    {"1", MissionCommand::moveto, Vec2(450, 0), FormationShape::wedge},
    {"2", MissionCommand::moveto, Vec2(0, 0), FormationShape::column},
    {"3", MissionCommand::stop, Vec2(0, 0), FormationShape::none},
}};

const std::array<ObstacleReading, 6> kObstacles{{
    {Vec2(150, 40), 10}, {Vec2(190, -55), 12}, {Vec2(250, 5), 8},
    {Vec2(300, 70), 15}, {Vec2(330, -30), 9},  {Vec2(380, 20), 6},
}};

struct Team {
  std::array<std::unique_ptr<FormationRobot>, kRobots> robots;
  std::array<Vec2, kRobots> position;
  std::array<Perception, kRobots> perception;
  std::array<Command, kRobots> command;
  double time_s = 0.0;
  std::size_t step = 0;
  double step_started_s = 0.0;
  double error_sum_m = 0.0;  // formation error, summed over robot-cycles of the step
  long error_samples = 0;
  double min_clearance_m = 1e9;
  int collisions = 0;
  bool quiet = false;
  bool done = false;

  void sense(int i) {
    Perception& p = perception[i];
    const Step& s = kMission[step];
    p.time_s = time_s;
    p.robot_id = i;
    p.pose.position_m = position[i];
    p.obstacles.clear();
    for (const auto& o : kObstacles) {
      const Vec2 offset = o.offset_m - position[i];
      if (offset.norm() - o.radius_m <= kSensorRangeM) p.obstacles.push_back({offset, o.radius_m});
    }
    p.teammates.clear();
    for (int j = 0; j < kRobots; ++j) {
      if (j == i) continue;
      TeammateReading t;
      t.id = j;
      t.offset_m = position[j] - position[i];
      p.teammates.push_back(t);
    }
    p.mission.step_index = static_cast<std::int32_t>(step);
    p.mission.step_label = s.label;
    p.mission.command = s.command;
    p.mission.has_goal = s.command == MissionCommand::moveto;
    p.mission.goal_m = s.goal_m;
    p.mission.formation = s.formation;
    p.mission.reference = FormationReference::unit_center;
    p.mission.unit_members.clear();
    for (int j = 0; j < kRobots; ++j) p.mission.unit_members.push_back(j);
  }

  // One 10 Hz cycle of the whole team: sense, step every controller, move.
  void cycle() {
    if (done) return;
    const double dt = 1.0 / kRateHz;
    for (int i = 0; i < kRobots; ++i) {
      sense(i);
      robots[i]->step(perception[i], command[i]);
    }
    for (int i = 0; i < kRobots; ++i) {
      position[i] += command[i].velocity_mps * dt;
      const auto& f = robots[i]->formation_position();
      if (f.has_station) {
        error_sum_m += (f.station_m - position[i]).norm();
        ++error_samples;
      }
      for (const auto& o : kObstacles) {
        const double clearance = (o.offset_m - position[i]).norm() - o.radius_m;
        min_clearance_m = std::min(min_clearance_m, clearance);
        if (clearance < 0) ++collisions;
      }
    }
    time_s += dt;
    if (!quiet && std::fmod(time_s + 1e-9, 10.0) < dt) print_positions();
    check_step_done();
  }

  void print_positions() const {
    std::printf("  t=%6.1f s ", time_s);
    for (int i = 0; i < kRobots; ++i) std::printf(" r%d (%6.1f,%6.1f)", i, position[i].x(), position[i].y());
    std::printf("\n");
  }

  void check_step_done() {
    const Step& s = kMission[step];
    if (s.command != MissionCommand::moveto) {
      done = true;
      return;
    }
    // The step is done when the unit's centre is at the goal (the robots' own
    // success radius, 5 m, is for each robot; the unit arrives as a whole).
    Vec2 centre = Vec2::Zero();
    for (const auto& p : position) centre += p;
    centre /= kRobots;
    if ((centre - s.goal_m).norm() > 15.0 && time_s - step_started_s < 600.0) return;
    const double mean_error = error_samples ? error_sum_m / static_cast<double>(error_samples) : 0.0;
    std::printf("step %s %-7s to (%5.0f,%5.0f) in %-6s done after %6.1f s, mean formation error %5.2f m\n",
                s.label, "MOVETO", s.goal_m.x(), s.goal_m.y(), std::string(to_string(s.formation)).c_str(),
                time_s - step_started_s, mean_error);
    ++step;
    step_started_s = time_s;
    error_sum_m = 0.0;
    error_samples = 0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 5052;  // example_formation's SET SEED
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--quiet") == 0) {
      quiet = true;
    } else {
      std::fprintf(stderr, "usage: formation_run [--seed N] [--quiet]\n");
      return 2;
    }
  }

  Team team;
  team.quiet = quiet;
  for (int i = 0; i < kRobots; ++i) {
    FormationRobotConfig config;
    config.noise.seed = seed + static_cast<std::uint64_t>(i);
    std::string error;
    team.robots[i] = FormationRobot::create(config, &error);
    if (!team.robots[i]) {
      std::fprintf(stderr, "formation_run: %s\n", error.c_str());
      return 1;
    }
    // Start in a loose cluster around the origin.
    team.position[i] = Vec2(-20.0 + 13.0 * i, (i % 2 ? 15.0 : -15.0));
  }

  exec::ManualClock clock;
  exec::Executive executive({kRateHz}, clock);
  std::string error;
  if (!executive.add_task({"team", kRateHz, 100000, exec::TaskFn::member<&Team::cycle>(team)}, &error) ||
      !executive.start(&error)) {
    std::fprintf(stderr, "formation_run: %s\n", error.c_str());
    return 1;
  }
  std::printf("formation_run: 4 formation robots, %zu obstacles, seed %llu, %.0f Hz\n", kObstacles.size(),
              static_cast<unsigned long long>(seed), kRateHz);
  while (!team.done && executive.stats().cycles < 20000) executive.run_for(1);

  std::printf("finished at t=%.1f s after %llu cycles: min obstacle clearance %.2f m, %d collisions\n",
              team.time_s, static_cast<unsigned long long>(executive.stats().cycles), team.min_clearance_m,
              team.collisions);
  return team.collisions == 0 && team.done ? 0 : 1;
}
