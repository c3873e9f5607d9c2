// Why teams stall in obstacle fields (docs/experiments.md), pinned in a small world:
// testdata/stall/pinned, four scouts in a unit-center line across 20 boulders, run in
// process as `mlab run --inproc` runs it. Without avoid-past (the original robot) the
// team stands still in a local minimum of the summed schemas: one robot's formation
// station lies inside a boulder's safety margin, so move-to-goal and maintain-formation
// push it into the boulder that avoid-obstacle pushes it back from, and the teammates'
// maintain-formation (gain 1) holds them against move-to-goal (0.8). Avoid-past, the
// scouts' default, takes the same team through.

#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/run/sim_run.hpp"
#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/support/diagnostic.hpp"
#include "scouts.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace cohort;
using runtime::Vec2;

namespace {

const std::string kPinned = std::string(COHORT_STALL_TESTDATA_DIR) + "/pinned";

// The scouts' avoid-obstacle safety margin (m): inside it the repulsion is "infinite".
constexpr double kSafetyMarginM = 5.0;

// Where the robots stand at each tick of the MOVETO step, and the world's boulders.
struct Watch final : mlab::RunObserver {
  std::vector<render::CircleObstacle> obstacles;
  std::vector<double> times_s;
  std::vector<std::vector<mlab::RobotView>> robots;
  void on_start(const mlab::RunStart& start) override { obstacles = start.world.obstacles; }
  void on_turn(const mlab::RunTurn& turn) override {
    if (turn.executor.current_step() != 1) return;
    times_s.push_back(turn.view.time_s);
    robots.push_back(turn.view.robots);
  }
  void wait(std::chrono::steady_clock::duration) override {}
  void on_end(const mlab::RunTurn&) override {}
};

Vec2 centre(const std::vector<mlab::RobotView>& robots) {
  Vec2 sum = Vec2::Zero();
  for (const auto& r : robots) sum += r.position_m;
  return sum / static_cast<double>(robots.size());
}

// The distance (m) from `p` to the nearest boulder's edge; negative inside one.
double clearance(const std::vector<render::CircleObstacle>& obstacles, const Vec2& p) {
  double nearest = 1e9;
  for (const auto& o : obstacles) nearest = std::min(nearest, (o.centre_m - p).norm() - o.radius_m);
  return nearest;
}

// Every robot's unit-center station in the step's line, heading from the centre to the goal.
std::vector<Vec2> stations(const std::vector<mlab::RobotView>& robots, const Vec2& goal_m) {
  std::vector<std::int32_t> members;
  for (const auto& r : robots) members.push_back(r.id);
  std::sort(members.begin(), members.end());
  const Vec2 to_goal = goal_m - centre(robots);
  runtime::FormationConfig config;
  config.shape = runtime::FormationShape::line;
  std::vector<Vec2> out;
  for (const auto& r : robots) {
    runtime::Perception p;
    p.robot_id = r.id;
    p.pose.position_m = r.position_m;
    for (const auto& other : robots) {
      if (other.id == r.id) continue;
      runtime::TeammateReading t;
      t.id = other.id;
      t.offset_m = other.position_m - r.position_m;
      p.teammates.push_back(t);
    }
    out.push_back(runtime::detect_formation_position(config, members, p, std::atan2(to_goal.y(), to_goal.x())).station_m);
  }
  return out;
}

struct Run {
  mlab::RunResult result;
  Watch watch;
  Vec2 goal_m = Vec2::Zero();
};

// pinned, seed `seed`; with `avoid_past_gain`, the scouts' avoid-past gain set to it.
void run_pinned(std::uint64_t seed, std::optional<double> avoid_past_gain, Run* run) {
  support::Diagnostics diags;
  mlab::Plan plan;
  const bool loaded = mlab::load_plan(kPinned, &plan, diags);
  INFO(diags.render());
  REQUIRE(loaded);
  if (avoid_past_gain)
    for (auto& kind : plan.kinds) kind.parameters.emplace_back("navigation_avoid_past_gain", *avoid_past_gain);
  run->goal_m = plan.steps.at(1).commands.at(0).waypoints.back();
  mlab::SimRunOptions options;
  options.inproc = true;
  options.quiet = true;
  options.seed = seed;
  options.world.seed = seed;
  options.executor.step_timeout_s = 1500.0;
  options.default_controller = &generated::scout::make_controller;
  options.kinds.assign(plan.kinds.size(), mlab::ResolvedKind{"", true});
  options.observer = &run->watch;
  const std::atomic<bool> stop{false};
  std::ostringstream out, err;
  std::string error;
  const bool ran = mlab::run_in_simulator(plan, options, stop, out, err, &run->result, &error);
  INFO(error << err.str());
  REQUIRE(ran);
  REQUIRE(!run->watch.robots.empty());
}

}  // namespace

TEST_CASE("without avoid-past the line stalls where one robot's station lies inside a boulder's margin") {
  const std::uint64_t seed = GENERATE(as<std::uint64_t>{}, 1, 2, 3);
  INFO("seed " << seed);
  Run run;
  run_pinned(seed, 0.0, &run);
  CHECK(!run.result.completed);

  // Standing still: over the last 500 s of the step the team's centre moved less than 5 m,
  // far from the goal.
  const auto& ticks = run.watch.robots;
  const auto& times = run.watch.times_s;
  const auto from = std::find_if(times.begin(), times.end(), [&](double t) { return t >= times.back() - 500.0; });
  const std::size_t first = static_cast<std::size_t>(from - times.begin());
  const Vec2 end_centre = centre(ticks.back());
  CHECK((end_centre - centre(ticks[first])).norm() < 5.0);
  CHECK((run.goal_m - end_centre).norm() > 150.0);

  // The cause: a robot whose station is inside a boulder's safety margin, stopped in
  // that boulder's repulsion zone between itself and its station.
  const auto at = stations(ticks.back(), run.goal_m);
  int pinned = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double station_clearance = clearance(run.watch.obstacles, at[i]);
    const double robot_clearance = clearance(run.watch.obstacles, ticks.back()[i].position_m);
    if (station_clearance < kSafetyMarginM && robot_clearance > kSafetyMarginM && robot_clearance < 35.0) ++pinned;
  }
  CHECK(pinned >= 1);
}

TEST_CASE("with avoid-past, the scouts' default, the same line arrives") {
  const std::uint64_t seed = GENERATE(as<std::uint64_t>{}, 1, 2, 3);
  INFO("seed " << seed);
  Run run;
  run_pinned(seed, std::nullopt, &run);
  CHECK(run.result.completed);
  CHECK(run.result.obstacle_collisions == 0);
  CHECK((run.goal_m - centre(run.watch.robots.back())).norm() < 20.0);
}
