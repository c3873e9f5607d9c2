// aura.cnl's competitive coordination and the sensors of core.cnl and mission.cnl
// (aura_network.cnl) against the runtime called directly.

#include "cnl_lib_aura_network.hpp"
#include "cohort/runtime/aura/competitive.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/schemas/avoid_past.hpp"
#include "cohort/runtime/schemas/avoid_static_obstacle.hpp"
#include "cohort/runtime/schemas/move_to_goal.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>

namespace {

using namespace cohort::runtime;
using Network = cohort::generated::aura_network::AuraNetwork;

std::unique_ptr<Network> make_network() {
  std::string error;
  auto network = Network::create(3, &error);
  INFO(error);
  REQUIRE(network);
  return network;
}

Perception scene(const Vec2& obstacle_offset, bool teleop) {
  Perception p;
  p.time_s = 12.5;
  p.pose = Pose2{Vec2(10, 20), 0.7};
  p.speed_mps = 1.25;
  p.obstacles.push_back(ObstacleReading{obstacle_offset, 1.0});
  p.mission.command = teleop ? MissionCommand::telop : MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(40, 0);
  p.teleop.active = teleop;
  p.teleop.vector = Vec2(0, 0.6);
  return p;
}

struct Direct {
  CompetitionResult priority, strongest;
};

Direct direct(const Perception& p) {
  const Vec2 go = move_to_goal(MoveToGoalConfig{1}, p.mission.goal_m - p.pose.position_m);
  BoundedList<ObstacleReading, kMaxObstacles> near;
  for (const auto& o : p.obstacles)
    if (o.offset_m.norm() - o.radius_m <= 10) near.push_back(o);
  const Vec2 avoid = avoid_static_obstacle(AvoidStaticObstacleConfig{10, 1, false}, {near.begin(), near.size()});
  const Vec2 op = p.teleop.active ? p.teleop.vector : Vec2::Zero();
  const Competitor c[] = {{go, 1, 1}, {avoid, 1.5, 3}, {Vec2::Zero(), 1, 0}, {op, 1, 2}};
  const DriveLimits limits{2, 3};
  return {compete(CompetitionRule::priority, c, limits), compete(CompetitionRule::strongest, c, limits)};
}

}  // namespace

TEST_CASE("aura.cnl's compete picks the runtime's winner by priority and by strength") {
  auto network = make_network();
  // Obstacle far (no avoidance), near (avoidance, priority 3, wins), and teleoperated.
  const Perception scenes[] = {scene({30, 0}, false), scene({3, 0.5}, false), scene({30, 0}, true),
                               scene({1.5, -1.5}, true)};
  int avoided = 0;
  for (const auto& p : scenes) {
    Command command;
    network->step(p, command);
    const Direct want = direct(p);
    CHECK(network->by_priority() == want.priority.velocity_mps);
    CHECK(network->by_strength() == want.strongest.velocity_mps);
    CHECK(network->winner() == (want.priority.has_winner ? static_cast<int>(want.priority.winner) : -1));
    const Vec2 velocity = p.teleop.active ? p.teleop.vector : want.priority.velocity_mps;
    CHECK(network->velocity() == velocity);
    CHECK(command.mode == CommandMode::velocity);
    CHECK(command.velocity_mps == velocity);
    CHECK(command.speed_mps == velocity.norm());
    if (want.priority.winner == 1) ++avoided;
  }
  CHECK(avoided == 2);
}

TEST_CASE("core.cnl's and mission.cnl's sensors read the perception") {
  auto network = make_network();
  Perception p = scene({30, 0}, false);
  Command command;
  network->step(p, command);
  CHECK(network->time() == 12.5);
  CHECK(network->heading() == 0.7);
  CHECK(network->forward_speed() == 1.25);
  CHECK(network->pose().position_m == Vec2(10, 20));
  CHECK(network->pose().heading_rad == 0.7);
  CHECK(network->goal() == Vec2(40, 0));
  p.mission.has_goal = false;
  network->step(p, command);
  CHECK(network->goal() == Vec2(-1, -1));
  CHECK(network->winner() == -1);  // no goal, no obstacle in range, no joystick: nothing competes
  CHECK(network->by_priority() == Vec2::Zero());
}

TEST_CASE("aura.cnl's avoid_past remembers the current trip while the step moves the robot") {
  auto network = make_network();
  const AvoidPastConfig config{10, 60, 5, 1.5, 2.5, 0, 2, kAvoidPastMaxCells};
  AvoidPast direct_memory(config);
  Perception p = scene({30, 0}, false);  // MOVETO (40, 0), at (10, 20)
  Command command;
  // 20 s of slow moving (0.1 s cycles): the schema is the runtime's, bit for bit.
  Vec2 direct_out = Vec2::Zero();
  for (int i = 0; i < 200; ++i) {
    p.time_s = 12.5 + 0.1 * i;
    p.pose.position_m = Vec2(10 + 0.05 * i, 20);  // 10 m in 20 s: five visits in two cells
    network->step(p, command);
    direct_out = direct_memory.step(p.pose.position_m, p.time_s);
    REQUIRE(network->past() == direct_out);
  }
  CHECK(network->past().norm() > 0.1);

  // OCCUPY the same goal: no push, and nothing remembered while holding.
  p.mission.command = MissionCommand::occupy;
  for (int i = 0; i < 100; ++i) {
    p.time_s += 0.1;
    network->step(p, command);
    CHECK(network->past() == Vec2::Zero());
  }
  // MOVETO again, same goal: the trip's memory is still there (one more cycle of it).
  p.mission.command = MissionCommand::moveto;
  p.time_s += 0.1;
  network->step(p, command);
  direct_out = direct_memory.step(p.pose.position_m, p.time_s);
  CHECK(network->past() == direct_out);
  CHECK(network->past().norm() > 0.1);

  // A new goal starts a new trip: the memory is forgotten.
  p.mission.goal_m = Vec2(-40, 0);
  p.time_s += 0.1;
  network->step(p, command);
  CHECK(network->past() == Vec2::Zero());
}
