// The mission executor's rules, on plans built by hand (no parser, no simulator).

#include "cohort/mlab/run/mission_executor.hpp"

#include <catch2/catch.hpp>

using namespace cohort;
using namespace cohort::mlab;
using runtime::FormationShape;
using runtime::MissionCommand;
using runtime::Vec2;

namespace {

// Two units of two robots under one: scouts = (a: 0 1) (b: 2 3).
Plan team_plan() {
  Plan p;
  p.script_path = "test.cmdl";
  p.kinds.push_back({"ROBOT", "ROBOT", "", "", {}, {}, {}});
  for (int i = 0; i < 4; ++i) p.robots.push_back({i, 0, "r" + std::to_string(i)});
  p.units.push_back({"scouts", std::nullopt, {1, 2}, {0, 1, 2, 3}, {}});
  p.units.push_back({"a", 0, {}, {0, 1}, {}});
  p.units.push_back({"b", 0, {}, {2, 3}, {}});
  return p;
}

PlanCommand command(std::optional<std::size_t> unit, MissionCommand c, std::vector<Vec2> points = {}) {
  PlanCommand pc;
  pc.unit = unit;
  pc.command = c;
  pc.waypoints = std::move(points);
  return pc;
}

TeamView view_at(double t, std::vector<Vec2> positions) {
  TeamView v;
  v.time_s = t;
  for (std::size_t i = 0; i < positions.size(); ++i) v.robots.push_back({static_cast<std::int32_t>(i), positions[i], true});
  return v;
}

TeamView all_at(double t, Vec2 p, int n = 4) { return view_at(t, std::vector<Vec2>(static_cast<std::size_t>(n), p)); }

}  // namespace

TEST_CASE("START, MOVETO and QUIT run in order and the mission completes") {
  Plan p = team_plan();
  PlanCommand start = command(0, MissionCommand::start, {Vec2(0, 0)});
  start.start_spacing = Vec2(0, 20);
  PlanCommand move = command(0, MissionCommand::moveto, {Vec2(500, 0)});
  move.formation = FormationShape::column;
  p.steps.push_back({"0", {start}, {}});
  p.steps.push_back({"1", {move}, {}});
  p.steps.push_back({"2", {command(std::nullopt, MissionCommand::quit)}, {}});
  MissionExecutor ex(p, {});

  const auto starts = ex.start_poses();
  REQUIRE(starts.size() == 4);
  CHECK(starts[0].has_start);
  CHECK(starts[0].pose.position_m.y() == Approx(-30));
  CHECK(starts[3].pose.position_m.y() == Approx(30));
  CHECK(starts[0].pose.heading_rad == Approx(0.0).margin(1e-12));  // facing the first goal, east

  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  // START is done at once; MOVETO goes out to all four with the unit's members.
  REQUIRE(events.size() == 3);
  CHECK(events[0].kind == ProgressKind::step_started);
  CHECK(events[1].kind == ProgressKind::step_done);
  CHECK(events[2].kind == ProgressKind::step_started);
  CHECK(events[2].step_label == "1");
  CHECK(ex.current_step() == 1);
  const auto moveto = std::find_if(orders.begin(), orders.end(), [](const RobotOrder& o) {
    return o.step.command == MissionCommand::moveto;
  });
  REQUIRE(moveto != orders.end());
  CHECK(moveto->step.goal_m == Vec2(500, 0));
  CHECK(moveto->step.formation == FormationShape::column);
  CHECK(moveto->step.unit_members.size() == 4);
  CHECK(moveto->unit_name == "scouts");

  orders.clear();
  events.clear();
  ex.update(all_at(10, Vec2(100, 0)), &orders, &events);
  CHECK(events.empty());
  CHECK_FALSE(ex.finished());

  ex.update(all_at(60, Vec2(498, 0)), &orders, &events);
  CHECK(ex.finished());
  CHECK(ex.completed());
  CHECK(ex.steps_done() == 3);
  REQUIRE_FALSE(events.empty());
  CHECK(events.back().kind == ProgressKind::mission_completed);
}

TEST_CASE("a unit that first OCCUPYs its START area starts facing the goal it then drives to") {
  // democ: START AA-Alpha-1, OCCUPY AA-Alpha-1, MOVETO Split (north).
  Plan p = team_plan();
  PlanCommand start = command(0, MissionCommand::start, {Vec2(10, 10)});
  start.start_spacing = Vec2(0, 20);
  p.steps.push_back({"0", {start}, {}});
  p.steps.push_back({"1", {command(0, MissionCommand::occupy, {Vec2(10, 10)})}, {}});
  p.steps.push_back({"2", {command(0, MissionCommand::moveto, {Vec2(10, 200)})}, {}});
  const auto starts = MissionExecutor(p, {}).start_poses();
  REQUIRE(starts.size() == 4);
  for (const auto& s : starts) {
    CHECK(s.has_start);
    CHECK(s.pose.heading_rad == Approx(runtime::kPi / 2.0).epsilon(1e-12));
  }
}

TEST_CASE("a unit has arrived when its centre is within the success radius and slop") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(1, MissionCommand::moveto, {Vec2(100, 0)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  // Centre at (100, 16): 16 m > 5 + 10.
  ex.update(view_at(1, {Vec2(100, 16), Vec2(100, 16), Vec2(0, 0), Vec2(0, 0)}), &orders, &events);
  CHECK_FALSE(ex.finished());
  // Robots either side of the goal: the centre is on it.
  ex.update(view_at(2, {Vec2(100, 40), Vec2(100, -40), Vec2(0, 0), Vec2(0, 0)}), &orders, &events);
  CHECK(ex.finished());
}

TEST_CASE("NEW-ROBOT's navigation_success_radius sets a single robot's arrival") {
  Plan p;
  p.kinds.push_back({"slow", "robot", "", "", {{"navigation_success_radius", 0.3}}, {}, {}});
  p.robots.push_back({0, 0, "slow"});
  p.units.push_back({"u", std::nullopt, {}, {0}, {}});
  p.steps.push_back({"1", {command(0, MissionCommand::moveto, {Vec2(5, 5)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(view_at(1, {Vec2(5.4, 5)}), &orders, &events);
  CHECK_FALSE(ex.finished());
  ex.update(view_at(2, {Vec2(5.25, 5)}), &orders, &events);
  CHECK(ex.finished());
}

TEST_CASE("AND-joined commands: the step is done when every unit is") {
  Plan p = team_plan();
  p.steps.push_back({"3a", {command(1, MissionCommand::moveto, {Vec2(100, 0)}),
                            command(2, MissionCommand::moveto, {Vec2(0, 100)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  REQUIRE(orders.size() == 4);
  CHECK(orders[0].unit_name == "a");
  CHECK(orders[0].step.unit_members.size() == 2);
  CHECK(orders[2].step.goal_m == Vec2(0, 100));
  // a is there, b is not.
  ex.update(view_at(5, {Vec2(100, 0), Vec2(100, 0), Vec2(0, 50), Vec2(0, 50)}), &orders, &events);
  CHECK_FALSE(ex.finished());
  ex.update(view_at(9, {Vec2(100, 0), Vec2(100, 0), Vec2(0, 100), Vec2(0, 100)}), &orders, &events);
  CHECK(ex.finished());
  CHECK(ex.completed());
}

TEST_CASE("OCCUPY UNTIL TIMEOUT is done when the time has passed since the step began") {
  Plan p = team_plan();
  PlanCommand occupy = command(0, MissionCommand::occupy, {Vec2(0, 0)});
  occupy.timeout_s = 10;
  p.steps.push_back({"8", {occupy}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(100, Vec2(0, 0)), &orders, &events);
  CHECK_FALSE(ex.finished());
  ex.update(all_at(109.9, Vec2(0, 0)), &orders, &events);
  CHECK_FALSE(ex.finished());
  ex.update(all_at(110, Vec2(0, 0)), &orders, &events);
  CHECK(ex.finished());
}

TEST_CASE("OCCUPY without UNTIL is done once the unit holds the point") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(0, MissionCommand::occupy, {Vec2(50, 0)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  CHECK_FALSE(ex.finished());
  ex.update(all_at(5, Vec2(50, 1)), &orders, &events);
  CHECK(ex.finished());
}

TEST_CASE("with an operator, OCCUPY without UNTIL holds the point until the operator's continue") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(0, MissionCommand::occupy, {Vec2(50, 0)})}, {}});
  p.steps.push_back({"2", {command(std::nullopt, MissionCommand::quit)}, {}});
  ExecutorConfig config;
  config.operator_attached = true;
  MissionExecutor ex(p, config);
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  std::string why;
  CHECK_FALSE(ex.operator_continue(&why));  // before the first step
  CHECK(why == "no step is under way");
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  REQUIRE(events.size() == 1);
  CHECK(events[0].text == "scouts OCCUPY, until continue");
  CHECK(ex.waits_for_operator());
  ex.update(all_at(5, Vec2(50, 1)), &orders, &events);  // there, and holding it
  ex.update(all_at(900, Vec2(50, 1)), &orders, &events);
  CHECK_FALSE(ex.finished());
  CHECK(ex.current_step() == 0);
  CHECK(ex.operator_continue(&why));
  CHECK_FALSE(ex.waits_for_operator());
  ex.update(all_at(901, Vec2(50, 1)), &orders, &events);
  CHECK(ex.finished());
  CHECK(ex.completed());
  CHECK(events[1].kind == ProgressKind::step_done);
  CHECK(events[1].time_s == 901);
  CHECK(events[1].robots_arrived == 4);
}

TEST_CASE("with an operator, OCCUPY UNTIL TIMEOUT and MOVETO do not wait for continue, and a continue then is refused") {
  Plan p = team_plan();
  PlanCommand occupy = command(0, MissionCommand::occupy, {Vec2(0, 0)});
  occupy.timeout_s = 10;
  p.steps.push_back({"1", {command(0, MissionCommand::moveto, {Vec2(50, 0)})}, {}});
  p.steps.push_back({"2", {occupy}, {}});
  ExecutorConfig config;
  config.operator_attached = true;
  MissionExecutor ex(p, config);
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  std::string why;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  CHECK_FALSE(ex.waits_for_operator());
  CHECK_FALSE(ex.operator_continue(&why));
  CHECK(why == "step 1 does not wait for the operator (OCCUPY without UNTIL and TELOP do)");
  ex.update(all_at(5, Vec2(50, 0)), &orders, &events);
  CHECK(ex.current_step() == 1);
  ex.update(all_at(15, Vec2(0, 0)), &orders, &events);
  CHECK(ex.finished());
}

TEST_CASE("with an operator, TELOP hands the unit to the joystick until continue, headless nothing waits") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(1, MissionCommand::telop), command(2, MissionCommand::moveto, {Vec2(50, 0)})}, {}});
  ExecutorConfig config;
  config.operator_attached = true;
  MissionExecutor ex(p, config);
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  // Unit a is sent the TELOP step (no goal: the joystick drives), unit b its MOVETO.
  REQUIRE(orders.size() == 4);
  CHECK(orders[0].step.command == MissionCommand::telop);
  CHECK_FALSE(orders[0].step.has_goal);
  CHECK(orders[0].unit_name == "a");
  CHECK(events[0].text == "a TELOP, until continue AND b MOVETO");
  ex.update(all_at(30, Vec2(50, 0)), &orders, &events);  // b is there
  CHECK_FALSE(ex.finished());
  CHECK(ex.operator_continue(nullptr));
  ex.update(all_at(31, Vec2(50, 0)), &orders, &events);
  CHECK(ex.finished());

  MissionExecutor headless(p, {});
  std::string why;
  headless.update(all_at(0, Vec2(0, 0)), &orders, &events);
  CHECK_FALSE(headless.waits_for_operator());
  CHECK_FALSE(headless.operator_continue(&why));
  CHECK(why == "the run has no operator, so no step waits for one");
  headless.update(all_at(30, Vec2(50, 0)), &orders, &events);
  CHECK(headless.finished());
}

TEST_CASE("FORMATION holds until a step names another, SWEEPTO sweeps unless told") {
  Plan p = team_plan();
  PlanCommand wedge = command(0, MissionCommand::moveto, {Vec2(0, 0)});
  wedge.formation = FormationShape::wedge;
  p.steps.push_back({"1", {wedge}, {}});
  p.steps.push_back({"2", {command(0, MissionCommand::moveto, {Vec2(0, 0)})}, {}});
  p.steps.push_back({"3", {command(0, MissionCommand::sweepto, {Vec2(0, 0)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  REQUIRE(orders.size() == 12);
  CHECK(orders[0].step.formation == FormationShape::wedge);
  CHECK(orders[4].step.formation == FormationShape::wedge);
  CHECK(orders[8].step.formation == FormationShape::sweep);
  CHECK(orders[8].step.command == MissionCommand::sweepto);
}

TEST_CASE("FOLLOW sends the route's points one after the other") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(1, MissionCommand::follow, {Vec2(100, 0), Vec2(100, 100), Vec2(0, 100)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  REQUIRE(orders.size() == 2);
  CHECK(orders.back().step.goal_m == Vec2(100, 0));
  orders.clear();
  ex.update(view_at(10, {Vec2(100, 0), Vec2(100, 0), Vec2(0, 0), Vec2(0, 0)}), &orders, &events);
  REQUIRE(orders.size() == 2);
  CHECK(orders.back().step.goal_m == Vec2(100, 100));
  CHECK_FALSE(ex.finished());
  ex.update(view_at(20, {Vec2(100, 100), Vec2(100, 100), Vec2(0, 0), Vec2(0, 0)}), &orders, &events);
  CHECK(orders.back().step.goal_m == Vec2(0, 100));
  ex.update(view_at(30, {Vec2(0, 100), Vec2(0, 100), Vec2(0, 0), Vec2(0, 0)}), &orders, &events);
  CHECK(ex.finished());
}

TEST_CASE("a step not done within the step timeout fails the mission") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(0, MissionCommand::moveto, {Vec2(1000, 0)})}, {}});
  ExecutorConfig config;
  config.step_timeout_s = 60;
  MissionExecutor ex(p, config);
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  ex.update(all_at(60, Vec2(0, 0)), &orders, &events);
  CHECK_FALSE(ex.finished());
  ex.update(all_at(61, Vec2(0, 0)), &orders, &events);
  CHECK(ex.finished());
  CHECK_FALSE(ex.completed());
  CHECK(events.back().kind == ProgressKind::mission_failed);
  CHECK(events[events.size() - 2].kind == ProgressKind::step_failed);
}

TEST_CASE("lost robots leave their unit, a unit left empty skips its step, or stops the mission when asked") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(1, MissionCommand::moveto, {Vec2(100, 0)})}, {}});
  TeamView gone = all_at(5, Vec2(0, 0));
  gone.robots[0].alive = false;
  gone.robots[1].alive = false;
  for (bool stop_on_loss : {false, true}) {
    ExecutorConfig config;
    config.stop_on_loss = stop_on_loss;
    MissionExecutor ex(p, config);
    std::vector<RobotOrder> orders;
    std::vector<ProgressEvent> events;
    ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
    ex.update(gone, &orders, &events);
    CHECK(ex.finished());
    // Either way the mission is not completed: its step was never carried out.
    CHECK_FALSE(ex.completed());
    CHECK(events.back().kind == ProgressKind::mission_failed);
    CHECK(std::count_if(events.begin(), events.end(),
                        [](const ProgressEvent& e) { return e.kind == ProgressKind::robot_lost; }) == 2);
    const auto failed = std::find_if(events.begin(), events.end(),
                                     [](const ProgressEvent& e) { return e.kind == ProgressKind::step_failed; });
    REQUIRE(failed != events.end());
    if (stop_on_loss) {
      CHECK(failed->text == "a unit of the step has no robot left");
      CHECK(events.back().text == "stopped: a unit lost all its robots");
    } else {
      CHECK(failed->text == "skipped: a unit of the step has no robot left");
      CHECK(events.back().text.find("1 skipped") != std::string::npos);
    }
  }
}

TEST_CASE("a lost robot's unit mates get steps without it") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(0, MissionCommand::moveto, {Vec2(100, 0)})}, {}});
  p.steps.push_back({"2", {command(0, MissionCommand::moveto, {Vec2(200, 0)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  orders.clear();
  TeamView v = all_at(5, Vec2(100, 0));
  v.robots[2].alive = false;
  ex.update(v, &orders, &events);
  // Step 1 again without robot 2 (it was lost), then step 2: three orders each.
  REQUIRE(orders.size() == 6);
  CHECK(orders[0].step.goal_m == Vec2(100, 0));
  CHECK(orders.back().step.unit_members.size() == 3);
  CHECK(orders.back().step.goal_m == Vec2(200, 0));
}

TEST_CASE("when a robot is lost mid-step its unit mates get the step again without it") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(0, MissionCommand::moveto, {Vec2(500, 0)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  orders.clear();
  TeamView v = all_at(5, Vec2(10, 0));
  v.robots[1].alive = false;
  ex.update(v, &orders, &events);
  REQUIRE(orders.size() == 3);
  for (const auto& o : orders) {
    CHECK(o.robot_id != 1);
    CHECK(o.step.unit_members.size() == 3);
    CHECK(o.step.goal_m == Vec2(500, 0));
  }
}

TEST_CASE("a step whose one unit lost its robots while the other went on is skipped, not done") {
  // Step 1: a MOVETO (100, 0) AND b MOVETO (100, 0). a's robots are gone from the
  // first tick; b takes a while to arrive. The step ends when b arrives, as skipped.
  Plan p = team_plan();
  p.steps.push_back({"1", {command(1, MissionCommand::moveto, {Vec2(100, 0)}), command(2, MissionCommand::moveto, {Vec2(100, 0)})}, {}});
  p.steps.push_back({"2", {command(std::nullopt, MissionCommand::quit)}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  TeamView on_way = all_at(1, Vec2(0, 0));
  on_way.robots[0].alive = false;
  on_way.robots[1].alive = false;
  ex.update(on_way, &orders, &events);
  on_way.time_s = 2;
  ex.update(on_way, &orders, &events);  // a's command was ended on the tick before
  CHECK_FALSE(ex.finished());
  TeamView there = all_at(3, Vec2(100, 0));
  there.robots[0].alive = false;
  there.robots[1].alive = false;
  ex.update(there, &orders, &events);
  REQUIRE(ex.finished());
  CHECK_FALSE(ex.completed());
  CHECK(ex.steps_done() == 1);  // QUIT; step 1 was skipped
  CHECK(std::any_of(events.begin(), events.end(), [](const ProgressEvent& e) {
    return e.kind == ProgressKind::step_failed && e.step_label == "1" &&
           e.text == "skipped: a unit of the step has no robot left";
  }));
}

TEST_CASE("a lost robot heard from again rejoins its unit: its unit gets the step again with it") {
  Plan p = team_plan();
  p.steps.push_back({"1", {command(0, MissionCommand::moveto, {Vec2(500, 0)})}, {}});
  MissionExecutor ex(p, {});
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  ex.update(all_at(0, Vec2(0, 0)), &orders, &events);
  TeamView cut = all_at(5, Vec2(0, 0));
  cut.robots[3].alive = false;
  orders.clear();
  ex.update(cut, &orders, &events);
  REQUIRE(orders.size() == 3);
  CHECK(orders[0].step.unit_members.size() == 3);
  orders.clear();
  ex.update(all_at(10, Vec2(0, 0)), &orders, &events);
  // Back: the step again for all four, robot 3 among them.
  REQUIRE(orders.size() == 4);
  CHECK(orders[3].robot_id == 3);
  CHECK(orders[0].step.unit_members.size() == 4);
  CHECK(std::count_if(events.begin(), events.end(),
                      [](const ProgressEvent& e) { return e.kind == ProgressKind::robot_lost; }) == 1);
  const auto back = std::find_if(events.begin(), events.end(),
                                 [](const ProgressEvent& e) { return e.kind == ProgressKind::robot_rejoined; });
  REQUIRE(back != events.end());
  CHECK(back->text == "r3 rejoined the run");
  CHECK(back->time_s == 10.0);
  CHECK_FALSE(ex.finished());
}
