// fsa.cnl and objects.cnl (fsa_network.cnl, a foraging robot) against the runtime's
// Fsa built by hand with the same states, transitions and triggers, stepped on the
// same perceptions; and the object sensors and actions against the perception.

#include "cnl_lib_fsa_invalid_network.hpp"
#include "cnl_lib_fsa_network.hpp"
#include "cohort/runtime/fsa/fsa.hpp"
#include "cohort/runtime/fsa/trigger.hpp"
#include "cohort/runtime/perception.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

namespace {

using namespace cohort::runtime;
using Network = cohort::generated::fsa_network::FsaNetwork;

std::unique_ptr<Network> make_network() {
  std::string error;
  auto network = Network::create(5, &error);
  INFO(error);
  REQUIRE(network);
  return network;
}

// fsa_network.cnl's machine, by hand.
Fsa hand_built() {
  FsaSpec spec;
  for (const char* name : {"start", "wander", "approach", "grab", "deliver", "release", "hold"})
    spec.states.push_back(FsaState{name, static_cast<int>(spec.states.size()), nullptr, nullptr});
  Trigger at_basket = at_goal(2);
  at_basket.use_mission_goal = false;
  at_basket.goal_m = Vec2(100, 0);
  Trigger step_over;
  step_over.kind = TriggerKind::custom;
  step_over.custom = +[](const Perception& p, const void*) { return p.mission.command != MissionCommand::occupy; };
  spec.transitions = {
      {0, 1, immediate()},
      {1, 6, mission_step(MissionCommand::occupy)},
      {1, 2, detect("can", "red")},
      {2, 3, near("can", 1.5, "red")},
      {2, 1, lost("can", "red")},
      {3, 4, holding("can")},
      {3, 1, timeout(3)},
      {4, 5, at_basket},
      {5, 1, negated(holding(""))},
      {6, 0, at_goal(1)},
      {6, 1, step_over},
  };
  std::string error;
  auto fsa = Fsa::build(spec, &error);
  INFO(error);
  REQUIRE(fsa);
  return *fsa;
}

ObjectReading object(std::int32_t id, const char* kind, const char* colour, const Vec2& offset_m) {
  ObjectReading o;
  o.id = id;
  o.kind = kind;
  o.colour = colour;
  o.offset_m = offset_m;
  o.radius_m = 0.25;
  return o;
}

// One cycle per second; the robot at `position`, the objects `seen`.
struct Cycle {
  Vec2 position;
  std::vector<ObjectReading> seen;
  std::int32_t holding = -1;
  MissionCommand command = MissionCommand::moveto;
  std::int32_t step_index = 0;
};

Perception perception(double t_s, const Cycle& c) {
  Perception p;
  p.time_s = t_s;
  p.robot_id = 1;
  p.pose.position_m = c.position;
  for (const auto& o : c.seen) p.objects.push_back(o);
  p.holding_object_id = c.holding;
  if (c.holding >= 0) p.holding_kind = "Can";
  p.mission.step_index = c.step_index;
  p.mission.command = c.command;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(50, 50);
  return p;
}

}  // namespace

TEST_CASE("fsa.cnl runs the runtime's Fsa through every trigger, state for state") {
  auto network = make_network();
  Fsa want = hand_built();
  const auto blue_can = object(4, "can", "blue", {2, 0});
  const auto red_can_far = object(7, "can", "red", {6, 0});
  const auto red_can_near = object(7, "can", "red", {1.2, 0.3});
  const auto basket = object(9, "basket", "", {20, 0});
  const std::vector<Cycle> script = {
      {{0, 0}, {}},                                           // start
      {{0, 0}, {}},                                           // immediate: wander
      {{1, 0}, {blue_can}},                                   // a blue can is not a red one
      {{2, 0}, {blue_can, red_can_far}},                      // detect: approach
      {{3, 0}, {}},                                           // lost: wander
      {{4, 0}, {red_can_far, basket}},                        // approach again
      {{5, 0}, {red_can_near, basket}},                       // near: grab (pick up)
      {{5, 0}, {red_can_near}},                               // not yet holding
      {{5, 0}, {red_can_near}},
      {{5, 0}, {red_can_near}},                               // 3 s in grab: timeout, wander
      {{5, 0}, {red_can_near}},                               // detect: approach
      {{5, 0}, {red_can_near}},                               // near: grab
      {{5, 0}, {}, 7},                                        // holding: deliver
      {{60, 0}, {}, 7},
      {{99, 1}, {}, 7},                                       // at the basket: release (drop)
      {{99, 1}, {}, 7},                                       // still holding
      {{99, 1}, {}},                                          // dropped: wander
      {{99, 1}, {}, -1, MissionCommand::occupy, 1},           // a new OCCUPY step: hold
      {{70, 60}, {}, -1, MissionCommand::occupy, 1},
      {{50.5, 50.5}, {}, -1, MissionCommand::occupy, 1},      // at the goal: start
      {{50.5, 50.5}, {}, -1, MissionCommand::occupy, 1},      // immediate: wander
      {{50.5, 50.5}, {}, -1, MissionCommand::occupy, 1},      // the same step does not restart
      {{50.5, 50.5}, {}, -1, MissionCommand::occupy, 2},      // a newer one does: hold
      {{0, 0}, {}, -1, MissionCommand::moveto, 3},            // the step is over: wander
  };
  const std::vector<std::string> states = {
      "start",   "wander", "wander", "approach", "wander", "approach", "grab",    "grab",
      "grab",    "wander", "approach", "grab",   "deliver", "deliver", "release", "release",
      "wander",  "hold",   "hold",   "start",    "wander", "wander",   "hold",    "wander"};
  REQUIRE(script.size() == states.size());
  std::int32_t previous = -2;
  for (std::size_t i = 0; i < script.size(); ++i) {
    INFO("cycle " << i);
    const Perception p = perception(static_cast<double>(i), script[i]);
    Command command;
    network->step(p, command);
    const std::size_t s = want.step(p);
    CHECK(network->plan().index == static_cast<std::int32_t>(s));
    CHECK(network->plan().name == want.current().name);
    CHECK(network->plan().name.view() == states[i]);
    CHECK(command.fsa_state == network->plan().index);
    CHECK(command.fsa_state_name == network->plan().name);
    CHECK(network->entered() == (network->plan().index != previous));
    previous = network->plan().index;
    // The actions: pick up the target while grabbing, drop while releasing.
    const Action action = states[i] == "grab" ? Action::pick_up : states[i] == "release" ? Action::drop : Action::none;
    CHECK(command.action == action);
    CHECK(command.action_object_id == (action == Action::none ? -1 : network->target_id()));
    CHECK(command.mode == CommandMode::velocity);
  }
  CHECK(network->plan().index == static_cast<std::int32_t>(want.state()));
}

TEST_CASE("objects.cnl's sensors pick objects by kind and colour and see what is held") {
  auto network = make_network();
  Cycle c{{10, 10}, {object(1, "can", "red", {4, 3}), object(2, "CAN", "Red", {1, 1}), object(3, "can", "blue", {0.5, 0}),
                     object(4, "basket", "red", {0.2, 0})}};
  c.holding = 5;
  Command command;
  network->step(perception(0, c), command);
  REQUIRE(network->red_cans().size() == 2);  // case-insensitive, kind and colour both
  CHECK(network->red_cans()[0].id == 1);
  CHECK(network->red_cans()[1].id == 2);
  CHECK(network->target().id == 2);  // the nearer
  CHECK(network->target_seen());
  CHECK(network->target_id() == 2);
  CHECK(network->target_offset() == Vec2(1, 1));
  CHECK(network->target_at() == Vec2(11, 11));
  CHECK(network->target_distance() == Vec2(1, 1).norm() - 0.25);
  CHECK(network->has_can());  // holding_kind "Can"
  CHECK(network->held() == 5);

  c.seen = {object(3, "can", "blue", {0.5, 0})};
  c.holding = -1;
  network->step(perception(1, c), command);
  CHECK(network->red_cans().empty());
  CHECK_FALSE(network->target_seen());
  CHECK(network->target_id() == -1);
  CHECK(network->target_offset() == Vec2::Zero());
  CHECK(network->target_at() == Vec2(10, 10));
  CHECK_FALSE(network->has_can());
  CHECK(network->held() == -1);
}

TEST_CASE("fsa.cnl re-enters its state when a trigger's parameter changes") {
  auto network = make_network();
  Command command;
  const Cycle wander{{0, 0}, {}};
  network->step(perception(0, wander), command);
  network->step(perception(1, wander), command);
  REQUIRE(network->plan().name.view() == "wander");
  std::string error;
  CHECK_FALSE(network->parameters().set("grab_timeout", -1, &error));  // out of the declared range
  REQUIRE(network->parameters().set("grab_timeout", 10, &error));
  network->step(perception(2, wander), command);
  CHECK(network->plan().name.view() == "wander");  // rebuilt, still wandering
  // Grab for longer than the old 3 s timeout: the new 10 s one holds.
  const Cycle near_can{{0, 0}, {object(7, "can", "red", {1, 0})}};
  network->step(perception(3, near_can), command);  // approach
  network->step(perception(4, near_can), command);  // grab
  REQUIRE(network->plan().name.view() == "grab");
  for (int t = 5; t < 14; ++t) network->step(perception(t, near_can), command);
  CHECK(network->plan().name.view() == "grab");
  network->step(perception(14, near_can), command);
  CHECK(network->plan().name.view() == "wander");
}

TEST_CASE("fsa.cnl shows state -1 for a table naming an unknown state and the robot stands still") {
  std::string error;
  auto network = cohort::generated::fsa_invalid_network::FsaInvalidNetwork::create(1, &error);
  INFO(error);
  REQUIRE(network);  // the table is not checked at create time
  for (int t = 0; t < 3; ++t) {
    Command command;
    network->step(perception(t, Cycle{{0, 0}, {}}), command);
    CHECK(network->plan().index == -1);
    CHECK(network->plan().name.view() == "invalid fsa");
    CHECK(command.fsa_state == -1);
    CHECK(command.velocity_mps == Vec2::Zero());
  }
}
