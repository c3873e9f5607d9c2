#include "cohort/runtime/fsa/fsa.hpp"
#include "cohort/runtime/fsa/trigger.hpp"

#include <catch2/catch.hpp>

using namespace cohort::runtime;

namespace {

ObjectReading object(std::int32_t id, std::string_view kind, std::string_view colour, Vec2 offset) {
  ObjectReading o;
  o.id = id;
  o.kind = kind;
  o.colour = colour;
  o.offset_m = offset;
  o.radius_m = 0.2;
  return o;
}

// The report's Figure 17: the trash-collecting robot.
enum State : std::size_t { LookForCan, PickUpCan, LookForBasket, PutCan };

FsaSpec trash_collector(int* entries) {
  FsaSpec spec;
  auto count_entry = [](void* c) { ++*static_cast<int*>(c); };
  spec.states = {{"Look_for_can", 0, count_entry, entries},
                 {"Pick_up_can", 1, count_entry, entries},
                 {"Look_for_basket", 2, count_entry, entries},
                 {"Put_can", 3, count_entry, entries}};
  spec.transitions = {
      {LookForCan, PickUpCan, detect("can")},
      {PickUpCan, LookForBasket, holding("can")},
      {PickUpCan, LookForCan, lost("can")},
      {LookForBasket, PutCan, near("basket", 1.0)},
      {LookForBasket, LookForCan, negated(holding("can"))},
      {PutCan, LookForCan, negated(holding("can"))},
  };
  spec.start = LookForCan;
  return spec;
}

}  // namespace

TEST_CASE("trash collector FSA follows the report's Figure 17, with fall-back when the can is lost") {
  int entries = 0;
  std::string error;
  auto fsa = Fsa::build(trash_collector(&entries), &error);
  REQUIRE(fsa);
  Perception p;
  CHECK(fsa->step(p) == LookForCan);
  CHECK(entries == 1);
  CHECK(fsa->step(p) == LookForCan);  // nothing seen

  p.objects.push_back(object(1, "can", "red", Vec2(3, 0)));
  CHECK(fsa->step(p) == PickUpCan);
  CHECK(std::string(fsa->current().name.view()) == "Pick_up_can");

  p.objects.clear();  // the can is gone: fall back
  CHECK(fsa->step(p) == LookForCan);

  p.objects.push_back(object(1, "can", "red", Vec2(0.2, 0)));
  CHECK(fsa->step(p) == PickUpCan);
  p.holding_object_id = 1;
  p.holding_kind = "can";
  CHECK(fsa->step(p) == LookForBasket);

  p.objects.clear();
  p.objects.push_back(object(2, "basket", "blue", Vec2(3, 0)));
  CHECK(fsa->step(p) == LookForBasket);  // basket seen but not near
  p.objects[0].offset_m = Vec2(0.6, 0.6);
  CHECK(fsa->step(p) == PutCan);
  p.holding_object_id = -1;
  CHECK(fsa->step(p) == LookForCan);
  CHECK(fsa->transitions_taken() == 6);
  CHECK(entries == 7);
}

TEST_CASE("at most one transition is taken per cycle, the first that fires in declaration order") {
  FsaSpec spec;
  spec.states = {{"A", 0}, {"B", 1}, {"C", 2}};
  spec.transitions = {{0, 1, immediate()}, {0, 2, immediate()}, {1, 2, immediate()}};
  std::string error;
  auto fsa = Fsa::build(spec, &error);
  REQUIRE(fsa);
  Perception p;
  CHECK(fsa->step(p) == 0);  // first cycle enters the start state
  CHECK(fsa->step(p) == 1);
  CHECK(fsa->step(p) == 2);
  CHECK(fsa->step(p) == 2);
  fsa->reset();
  CHECK(fsa->step(p) == 0);
}

TEST_CASE("timeout counts from the state's entry in perception time") {
  FsaSpec spec;
  spec.states = {{"Occupy", 0}, {"Done", 1}};
  spec.transitions = {{0, 1, timeout(5.0)}};
  std::string error;
  auto fsa = Fsa::build(spec, &error);
  REQUIRE(fsa);
  Perception p;
  p.time_s = 10.0;
  fsa->step(p);
  CHECK(fsa->state_entered_s() == 10.0);
  p.time_s = 14.999;
  CHECK(fsa->step(p) == 0);
  p.time_s = 15.0;
  CHECK(fsa->step(p) == 1);
}

TEST_CASE("mission-step trigger fires on a new step of its command, not on the step just finished") {
  FsaSpec spec;
  spec.states = {{"Wait", 0}, {"Advance", 1}};
  spec.transitions = {{0, 1, mission_step(MissionCommand::moveto)}, {1, 0, at_goal(10.0)}};
  std::string error;
  auto fsa = Fsa::build(spec, &error);
  REQUIRE(fsa);
  Perception p;
  fsa->step(p);
  CHECK(fsa->step(p) == 0);  // no step yet
  p.mission.step_index = 0;
  p.mission.command = MissionCommand::stop;
  CHECK(fsa->step(p) == 0);
  p.mission.step_index = 1;
  p.mission.command = MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(100, 0);
  CHECK(fsa->step(p) == 1);
  p.pose.position_m = Vec2(90.5, 0);
  CHECK(fsa->step(p) == 0);  // within 10 m
  CHECK(fsa->step(p) == 0);  // step 1 is done: no restart
  p.mission.step_index = 2;
  p.mission.goal_m = Vec2(0, 0);
  CHECK(fsa->step(p) == 1);
}

TEST_CASE("triggers: detect by kind or colour, near by distance, holding and lost") {
  Perception p;
  TriggerContext c;
  p.objects.push_back(object(4, "flag", "red", Vec2(3, 4)));
  CHECK(evaluate(detect("flag"), p, c));
  CHECK(evaluate(detect("FLAG"), p, c));
  CHECK(evaluate(detect("", "red"), p, c));
  CHECK_FALSE(evaluate(detect("flag", "blue"), p, c));
  CHECK_FALSE(evaluate(detect("can"), p, c));
  CHECK(evaluate(near("flag", 5.0), p, c));
  CHECK_FALSE(evaluate(near("flag", 4.99), p, c));
  CHECK_FALSE(evaluate(holding("flag"), p, c));
  CHECK_FALSE(evaluate(lost("flag"), p, c));
  CHECK(evaluate(lost("can"), p, c));
  p.holding_object_id = 9;
  p.holding_kind = "can";
  CHECK(evaluate(holding("can"), p, c));
  CHECK(evaluate(holding(""), p, c));
  CHECK_FALSE(evaluate(lost("can"), p, c));
  CHECK(evaluate(negated(holding("flag")), p, c));
}

TEST_CASE("at-goal uses the mission goal or a fixed point, and never fires without a goal") {
  Perception p;
  TriggerContext c;
  CHECK_FALSE(evaluate(at_goal(1e9), p, c));
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(3, 4);
  CHECK(evaluate(at_goal(5.0), p, c));
  CHECK_FALSE(evaluate(at_goal(4.999), p, c));
  Trigger fixed = at_goal(1.0);
  fixed.use_mission_goal = false;
  fixed.goal_m = Vec2(0.5, 0.5);
  CHECK(evaluate(fixed, p, c));
  p.pose.position_m = Vec2(std::nan(""), 0);
  CHECK_FALSE(evaluate(fixed, p, c));
}

TEST_CASE("custom triggers call the supplied function") {
  Trigger t;
  t.kind = TriggerKind::custom;
  const double threshold = 2.0;
  t.custom = [](const Perception& p, const void* ctx) { return p.speed_mps > *static_cast<const double*>(ctx); };
  t.custom_context = &threshold;
  Perception p;
  TriggerContext c;
  CHECK_FALSE(evaluate(t, p, c));
  p.speed_mps = 2.5;
  CHECK(evaluate(t, p, c));
}

TEST_CASE("invalid FSAs are refused with a message naming the state or transition") {
  std::string error;
  CHECK_FALSE(Fsa::build(FsaSpec{}, &error));
  CHECK(error == "fsa: no states");
  FsaSpec twice;
  twice.states = {{"Wait", 0}, {"wait", 1}};
  CHECK_FALSE(Fsa::build(twice, &error));
  CHECK(error == "fsa: state 'wait' is defined twice");
  FsaSpec bad_start;
  bad_start.states = {{"Wait", 0}};
  bad_start.start = 3;
  CHECK_FALSE(Fsa::build(bad_start, &error));
  CHECK(error == "fsa: start state 3 is not one of the 1 states");
  FsaSpec dangling;
  dangling.states = {{"Wait", 0}};
  dangling.transitions = {{0, 2, immediate()}};
  CHECK_FALSE(Fsa::build(dangling, &error));
  CHECK(error == "fsa: transition 0 joins a state that does not exist (0 -> 2)");
  FsaSpec bad_trigger;
  bad_trigger.states = {{"A", 0}, {"B", 1}};
  bad_trigger.transitions = {{0, 1, timeout(-1)}};
  CHECK_FALSE(Fsa::build(bad_trigger, &error));
  CHECK(error == "fsa: transition 0 (A -> B): trigger.timeout_s = -1: must be >= 0");
  FsaSpec unnamed;
  unnamed.states = {{"", 0}};
  CHECK_FALSE(Fsa::build(unnamed, &error));
  CHECK(error == "fsa: state 0 has no name");
}
