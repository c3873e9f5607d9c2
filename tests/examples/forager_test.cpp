// The forager (examples/forager/forager.cdl, compiled CDL -> CNL -> C++ in the
// build) in the simulator: three robots wander a walled field, acquire the
// attractors they detect and return them home, where they drop them.

#include "cohort/odl/find_point.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "cohort/support/diagnostic.hpp"
#include "forager.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>
#include <utility>

namespace {

using cohort::sim::Vec2;
using Forager = cohort::generated::forager::Forager;

struct Field {
  cohort::odl::Overlay overlay;
  std::unique_ptr<cohort::sim::Simulation> simulation;
  std::unique_ptr<cohort::sim::InProcessTeam> team;
  std::vector<Forager*> robots;
  std::vector<std::string> last_state;
  std::set<std::string> visited;                             // every state any robot was in
  std::map<std::pair<std::string, std::string>, int> moves;  // transitions taken, all robots

  Field() {
    cohort::support::Diagnostics diagnostics;
    REQUIRE(cohort::odl::load_overlay(std::string(COHORT_EXAMPLES_TESTDATA) + "/forage_field.ovl", &overlay,
                                           diagnostics));
    cohort::sim::ScenarioOptions options;
    options.robots = 3;
    options.start = "PP-Start";
    options.goal = "PP-End";
    options.start_spacing_m = 8;
    options.sensor_range_m = 20;
    options.seed = 7;
    std::string error;
    const auto config = cohort::sim::make_scenario(overlay, options, &error);
    INFO(error);
    REQUIRE(config);
    simulation = cohort::sim::Simulation::create(overlay, *config, &error);
    INFO(error);
    REQUIRE(simulation);
    std::vector<std::unique_ptr<cohort::runtime::Controller>> controllers;
    for (auto id : simulation->robot_ids()) {
      auto robot = Forager::create(options.seed + static_cast<std::uint64_t>(id), &error);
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
      if (!last_state[i].empty() && now != last_state[i]) ++moves[{last_state[i], now}];
      last_state[i] = now;
    }
  }

  // Attractors dropped at home: inside the home container, within its radius of
  // forager.cdl's home point.
  int attractors_home() const {
    const Vec2 home = *cohort::odl::find_point(overlay, "PP-Home");
    int n = 0;
    for (const auto& o : simulation->state().objects) {
      if (o.kind != "attractor" || o.inside < 0 || o.carried_by >= 0) continue;
      const auto& container = simulation->state().objects[static_cast<std::size_t>(o.inside)];
      if (container.colour == "home" && (o.position_m - home).norm() <= container.radius_m) ++n;
    }
    return n;
  }
  double time_s() const { return simulation->metrics().time_s; }
};

}  // namespace

TEST_CASE("the foragers return the attractors they find home") {
  Field field;
  // All eight home, or five simulated minutes.
  while (field.time_s() < 300 && field.attractors_home() < 8) field.tick();
  const int home = field.attractors_home();
  const int fall_backs = field.moves[{"Acquire", "Wander"}];
  WARN("attractors home: " << home << " after " << field.time_s() << " s simulated; Acquire -> Wander " << fall_backs
                           << " times");
  CHECK(home >= 3);
  for (const char* s : {"Wander", "Acquire", "Return_home", "Drop"}) CHECK(field.visited.count(s) == 1);
  CHECK(field.moves[{"Wander", "Acquire"}] >= 3);
  CHECK(field.moves[{"Acquire", "Return_home"}] >= 3);
  CHECK(field.moves[{"Return_home", "Drop"}] >= 3);
  CHECK(field.moves[{"Drop", "Wander"}] >= 3);
  CHECK(field.simulation->metrics().obstacle_collisions == 0);
  CHECK(field.simulation->metrics().robot_collisions == 0);
}
