// The trash collector of the report's Figure 17 (examples/trash_collector/
// trash_collector.cdl, compiled CDL -> CNL -> C++ in the build) in the simulator:
// two robots wander a walled yard, pick up the red soda cans they find and put them
// in the recycling baskets; and the fall-back when the can a robot goes for is lost
// (a teammate takes it first).

#include "cohort/odl/parser.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "cohort/support/diagnostic.hpp"
#include "trash_collector.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>
#include <utility>

namespace {

using cohort::sim::Vec2;
using Collector = cohort::generated::trash_collector::TrashCollector;

struct Yard {
  cohort::odl::Overlay overlay;
  std::unique_ptr<cohort::sim::Simulation> simulation;
  std::unique_ptr<cohort::sim::InProcessTeam> team;
  std::vector<Collector*> robots;
  std::vector<std::string> last_state;
  std::map<std::string, double> seconds_in;                 // robot-seconds in each state
  std::set<std::string> visited;                          // every state any robot was in
  std::map<std::pair<std::string, std::string>, int> moves;  // transitions taken, all robots

  Yard(const char* file, int robots_n, double spacing_m) {
    cohort::support::Diagnostics diagnostics;
    REQUIRE(cohort::odl::load_overlay(std::string(COHORT_EXAMPLES_TESTDATA) + "/" + file, &overlay, diagnostics));
    cohort::sim::ScenarioOptions options;
    options.robots = robots_n;
    options.start = "PP-Start";
    options.goal = "PP-End";
    options.start_spacing_m = spacing_m;
    options.sensor_range_m = 20;
    options.seed = 11;
    std::string error;
    const auto config = cohort::sim::make_scenario(overlay, options, &error);
    INFO(error);
    REQUIRE(config);
    simulation = cohort::sim::Simulation::create(overlay, *config, &error);
    INFO(error);
    REQUIRE(simulation);
    std::vector<std::unique_ptr<cohort::runtime::Controller>> controllers;
    for (auto id : simulation->robot_ids()) {
      auto robot = Collector::create(options.seed + static_cast<std::uint64_t>(id), &error);
      INFO(error);
      REQUIRE(robot);
      robots.push_back(robot.get());
      controllers.push_back(std::move(robot));
    }
    team = std::make_unique<cohort::sim::InProcessTeam>(*simulation, std::move(controllers));
    last_state.assign(robots.size(), "");
  }

  std::string state(std::size_t i) const { return std::string(robots[i]->state().name.view()); }

  void tick() {
    team->tick();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string now = state(i);
      visited.insert(now);
      seconds_in[now] += simulation->control_period_s();
      if (!last_state[i].empty() && now != last_state[i]) ++moves[{last_state[i], now}];
      last_state[i] = now;
    }
  }

  // Cans (movable objects) inside a basket.
  int cans_in_baskets() const {
    int n = 0;
    for (const auto& o : simulation->state().objects)
      if (o.movable && o.inside >= 0 && simulation->state().objects[static_cast<std::size_t>(o.inside)].kind == "basket")
        ++n;
    return n;
  }
  double time_s() const { return simulation->metrics().time_s; }
};

}  // namespace

TEST_CASE("the trash collectors put the cans they find in the baskets") {
  Yard yard("trash_yard.ovl", 2, 10);
  // All eight cans in, or five simulated minutes.
  while (yard.time_s() < 300 && yard.cans_in_baskets() < 8) yard.tick();
  const int delivered = yard.cans_in_baskets();
  const int fall_backs = yard.moves[{"Pick_up_can", "Look_for_can"}];
  WARN("cans in baskets: " << delivered << " after " << yard.time_s() << " s simulated; Pick_up_can -> Look_for_can "
                           << fall_backs << " times; robot-seconds Look_for_can " << yard.seconds_in["Look_for_can"]
                           << ", Pick_up_can " << yard.seconds_in["Pick_up_can"] << ", Look_for_basket "
                           << yard.seconds_in["Look_for_basket"] << ", Put_can " << yard.seconds_in["Put_can"]);
  CHECK(delivered >= 3);
  // The cycle of Figure 17, every state and its forward transitions.
  for (const char* s : {"Look_for_can", "Pick_up_can", "Look_for_basket", "Put_can"}) CHECK(yard.visited.count(s) == 1);
  CHECK(yard.moves[{"Look_for_can", "Pick_up_can"}] >= 3);
  CHECK(yard.moves[{"Pick_up_can", "Look_for_basket"}] >= 3);
  CHECK(yard.moves[{"Look_for_basket", "Put_can"}] >= 3);
  CHECK(yard.moves[{"Put_can", "Look_for_can"}] >= 3);
  CHECK(yard.simulation->metrics().obstacle_collisions == 0);
  CHECK(yard.simulation->metrics().robot_collisions == 0);
}

TEST_CASE("a trash collector whose can is taken falls back to looking for a can") {
  Yard yard("trash_race.ovl", 2, 10);
  // The robot nearer the can (25, 16) wins it.
  const auto& robots = yard.simulation->state().robots;
  REQUIRE(robots.size() == 2);
  const Vec2 can(25, 16);
  const std::size_t winner = (robots[0].pose.position_m - can).norm() < (robots[1].pose.position_m - can).norm() ? 0 : 1;
  const std::size_t loser = 1 - winner;
  // Both see the can on their first perception and go for it (the fsa moves on the
  // cycle after).
  yard.tick();
  yard.tick();
  CHECK(yard.state(winner) == "Pick_up_can");
  CHECK(yard.state(loser) == "Pick_up_can");
  std::vector<std::string> loser_states;
  while (yard.time_s() < 60 && yard.cans_in_baskets() < 1) {
    yard.tick();
    if (loser_states.empty() || loser_states.back() != yard.state(loser)) loser_states.push_back(yard.state(loser));
  }
  CHECK(yard.cans_in_baskets() == 1);
  // The loser fell back when the winner took the can, and never held it.
  CHECK(loser_states == std::vector<std::string>{"Pick_up_can", "Look_for_can"});
  CHECK(yard.moves[{"Pick_up_can", "Look_for_can"}] == 1);
  CHECK(yard.moves[{"Look_for_basket", "Put_can"}] == 1);
  CHECK(yard.simulation->metrics().obstacle_collisions == 0);
  CHECK(yard.simulation->metrics().robot_collisions == 0);
}

TEST_CASE("the trash collectors run the same twice from the same seed") {
  Yard a("trash_yard.ovl", 2, 10);
  Yard b("trash_yard.ovl", 2, 10);
  while (a.time_s() < 120) a.tick();
  while (b.time_s() < 120) b.tick();
  CHECK(a.simulation->metrics().trajectory_hash == b.simulation->metrics().trajectory_hash);
  CHECK(a.cans_in_baskets() == b.cans_in_baskets());
}
