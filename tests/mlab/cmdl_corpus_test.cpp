// Every CMDL script of the original MissionLab corpus parses unmodified and resolves
// against its overlay: a test per file, with the facts a reader can check by eye
// (units, robots, step labels, a goal in world coordinates, the warnings).

#include "corpus.hpp"

#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

using namespace cohort::mlab;
using cohort::support::Diagnostics;
using cohort::runtime::FormationShape;
using cohort::runtime::MissionCommand;
using cohort::runtime::Vec2;

namespace {

struct Loaded {
  Plan plan;
  std::vector<std::string> kinds;  // Each diagnostic's kind id, in order.
};

Loaded load(const std::filesystem::path& corpus, const std::string& script) {
  Loaded l;
  Diagnostics diags;
  const bool ok = load_plan((corpus / script).string(), &l.plan, diags);
  INFO(diags.render());
  REQUIRE(ok);
  REQUIRE(diags.error_count() == 0);
  for (const auto& d : diags.all()) {
    const auto* k = cmdl::kind_of(d);
    REQUIRE(k != nullptr);
    l.kinds.emplace_back(k->name);
  }
  return l;
}

std::vector<std::string> labels(const Plan& p) {
  std::vector<std::string> out;
  for (const auto& s : p.steps) out.push_back(s.label);
  return out;
}

std::vector<std::string> unit_names(const Plan& p) {
  std::vector<std::string> out;
  for (const auto& u : p.units) out.push_back(u.name);
  return out;
}

Vec2 goal(const Plan& p, std::size_t step, std::size_t command = 0) {
  return p.steps.at(step).commands.at(command).waypoints.at(0);
}

using Names = std::vector<std::string>;

// The formation demos share their shape: four ROBOTs in two pairs, 13 steps from 0 to 12.
void check_formation_demo(const Loaded& l, const std::string& kind) {
  CHECK(unit_names(l.plan) == Names{"scouts", "scouts-1", "scouts-2"});
  REQUIRE(l.plan.robots.size() == 4);
  CHECK(l.plan.kinds.at(l.plan.robots[0].kind).name == kind);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12"});
  CHECK(goal(l.plan, 0) == Vec2(50, 400));
  CHECK(goal(l.plan, 1) == Vec2(800, 400));
  CHECK(l.plan.steps[9].commands[0].formation == FormationShape::sweep);
  CHECK(l.plan.steps[12].commands[0].command == MissionCommand::quit);
}

}  // namespace

TEST_CASE("corpus box: four ROBOTs start at AA-AA1 spaced (5, -10) and occupy BP-End") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/box");
  CHECK(l.plan.mission_name == "Box Canyon");
  CHECK(unit_names(l.plan) == Names{"scouts"});
  CHECK(l.plan.robots.size() == 4);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "3", "4", "5"});
  CHECK(goal(l.plan, 0) == Vec2(25, 180));
  CHECK(l.plan.steps[0].commands[0].start_spacing == Vec2(5, -10));
  CHECK(goal(l.plan, 2) == Vec2(650, 300));
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus democ: two bluerobots in sub-units split to Rec-1 and Rec-2 by bare names") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/democ");
  CHECK(unit_names(l.plan) == Names{"scouts", "veh-a", "veh-b"});
  REQUIRE(l.plan.robots.size() == 2);
  CHECK(l.plan.kinds[0].executable == "mlab-2.0-robot");
  CHECK(l.plan.kinds[0].host.empty());
  CHECK(labels(l.plan) == Names{"0", "1", "2a", "2b", "3a", "3b", "4a", "4b", "5", "6", "11"});
  CHECK(l.plan.steps[1].commands[0].formation == FormationShape::none);
  CHECK(goal(l.plan, 2) == Vec2(500, 170));  // PP Split*, by its bare name.
  REQUIRE(l.plan.steps[4].commands.size() == 2);
  CHECK(goal(l.plan, 4, 1) == Vec2(590, 330));
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus democ-photo: the democ mission with ROBOTs and trails on") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/democ-photo");
  CHECK(unit_names(l.plan) == Names{"scouts", "veh-a", "veh-b"});
  CHECK(l.plan.kinds.at(0).name == "ROBOT");
  CHECK(l.plan.robots.size() == 2);
  CHECK(l.plan.steps.size() == 11);
  CHECK(l.plan.world.show_trails);
  CHECK(goal(l.plan, 6, 0) == Vec2(280, 490));
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus drv: the script's own SP line is the start, and tty_num is noted") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/drv");
  CHECK(unit_names(l.plan) == Names{"unit-george"});
  REQUIRE(l.plan.robots.size() == 1);
  const RobotKind& george = l.plan.kinds.at(0);
  CHECK(george.executable == "robot");
  CHECK(george.parameters.size() == 10);
  CHECK(george.parameters.back() == std::pair<std::string, double>{"max_velocity", 0.05});
  CHECK(george.settings == (std::vector<std::pair<std::string, std::string>>{{"robot_type", "DRV1"}, {"tty_num", "0"}}));
  CHECK(l.plan.world.robot_length_m == 0.8);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "3", "4", "5", "6"});
  CHECK(goal(l.plan, 0) == Vec2(3.4, 1.84));
  CHECK(goal(l.plan, 1) == Vec2(9.0, 4.3));
  CHECK(l.kinds == Names{"robot_setting_ignored"});
}

TEST_CASE("corpus example3: obstacles seeded, AND on its own line, AXIS-Gamma1 is PP Gamma1") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/example3");
  CHECK(unit_names(l.plan) == Names{"scouts", "scouts-1", "scouts-2"});
  CHECK(l.plan.robots.size() == 4);
  CHECK(l.plan.world.create_obstacles);
  CHECK(l.plan.world.obstacle_coverage_percent == 2);
  CHECK(l.plan.world.min_obstacle_radius_m == 6);
  CHECK(l.plan.world.seed == 945816565u);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "5", "6", "7", "8", "9", "10", "11", "12"});
  CHECK(goal(l.plan, 4) == Vec2(520, 300));
  REQUIRE(l.plan.steps[6].commands.size() == 2);
  CHECK(l.plan.steps[6].commands[1].timeout_s == 10);
  CHECK(l.plan.steps[8].commands[0].timeout_s == 20);
  CHECK(l.plan.steps[8].commands[0].formation == FormationShape::diamond);
  CHECK(l.kinds == Names{"setting_ignored", "point_of_other_kind"});
}

TEST_CASE("corpus example_formation: every formation between PP-CHARLIE and PP-DELTA") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/example_formation");
  check_formation_demo(l, "ROBOT");
  CHECK(l.plan.world.seed == 5052u);
  CHECK(l.kinds == Names{"setting_ignored"});
}

TEST_CASE("corpus example_multi: a NEW-ROBOT on another host, noted") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/example_multi");
  check_formation_demo(l, "desotorobot");
  CHECK(l.plan.kinds[0].executable == "~robot/mission.linux/src/robot/robot");
  CHECK(l.plan.kinds[0].colour == "red");
  CHECK(l.plan.kinds[0].host == "tinman.cc.gatech.edu");
  CHECK(l.kinds == Names{"setting_ignored", "host_ignored"});
}

TEST_CASE("corpus example_turn: a diamond that turns at PP-ECHO") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/example_turn");
  CHECK(l.plan.robots.size() == 4);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "3", "4", "11", "12"});
  CHECK(goal(l.plan, 2) == Vec2(400, 500));
  CHECK(l.plan.steps[2].commands[0].formation == FormationShape::diamond);
  CHECK(l.plan.world.max_obstacle_radius_m == 10);
  CHECK(l.kinds == Names{"setting_ignored"});
}

TEST_CASE("corpus peaceful: NEW-ROBOT over many lines, and the script's SP StartPlace") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/peaceful");
  CHECK(unit_names(l.plan) == Names{"peaceful-robot"});
  const RobotKind& slow = l.plan.kinds.at(0);
  CHECK(slow.name == "slow-robot");
  CHECK(slow.executable == "robot");
  CHECK(slow.colour == "green");
  CHECK(slow.parameters.size() == 5);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"});
  CHECK(goal(l.plan, 0) == Vec2(3.4, 4.54));
  CHECK(l.plan.steps[0].commands[0].start_spacing == Vec2(0, 0));
  CHECK(goal(l.plan, 3) == Vec2(6.7, 9.8));
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus robot-lab1: StartPlace is the overlay's hidden PP") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/robot-lab1");
  CHECK(unit_names(l.plan) == Names{"unit-stimpy"});
  CHECK(l.plan.robots.size() == 1);
  CHECK(l.plan.steps.size() == 7);
  CHECK(goal(l.plan, 0) == Vec2(3.4, 1.84));
  CHECK(l.plan.steps[0].commands[0].point_radius_m == 0.5);
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus robot-lab2: a parameter list whose last lines are comments") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/robot-lab2");
  CHECK(l.plan.kinds.at(0).parameters.size() == 5);
  CHECK(labels(l.plan) == Names{"0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"});
  CHECK(goal(l.plan, 1) == Vec2(11.6, 6.9));
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus squeeze: the box mission through a gap") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/squeeze");
  CHECK(l.plan.robots.size() == 4);
  CHECK(l.plan.steps.size() == 6);
  CHECK(goal(l.plan, 2) == Vec2(600, 300));
  CHECK(l.kinds.empty());
}

TEST_CASE("corpus tech-demo2 and tech-demo3: two and three ROBOTs along tech-demo.ovl") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded two = load(*corpus, "mlab-2.0_demos/tech-demo2");
  const Loaded three = load(*corpus, "mlab-2.0_demos/tech-demo3");
  CHECK(two.plan.robots.size() == 2);
  CHECK(three.plan.robots.size() == 3);
  for (const Loaded* l : {&two, &three}) {
    CHECK(labels(l->plan) == Names{"0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12"});
    CHECK(goal(l->plan, 2) == Vec2(125, 300));  // PP "1*", as PP-1.
    CHECK(goal(l->plan, 9) == Vec2(850, 300));
    CHECK(l->kinds.empty());
  }
}

TEST_CASE("corpus tech-demo4: two steps labelled 1, both run in order") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Loaded l = load(*corpus, "mlab-2.0_demos/tech-demo4");
  CHECK(l.plan.robots.size() == 4);
  CHECK(labels(l.plan) == Names{"0", "1", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12"});
  CHECK(l.plan.steps[1].commands[0].command == MissionCommand::occupy);
  CHECK(goal(l.plan, 2) == Vec2(40, 300));
  CHECK(l.kinds == Names{"duplicate_label"});
}

TEST_CASE("corpus usability Task0 and Task4 example: one CDL robot started at StartPlace") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  for (const char* script : {"usability_demos-1997/Task0/example", "usability_demos-1997/Task4/example"}) {
    INFO(script);
    const Loaded l = load(*corpus, script);
    CHECK(unit_names(l.plan) == Names{"all"});
    REQUIRE(l.plan.robots.size() == 1);
    CHECK(l.plan.kinds[0].executable == "exampleRobot1");
    CHECK(l.plan.kinds[0].settings ==
          (std::vector<std::pair<std::string, std::string>>{{"robot_type", "MRV2"}, {"run_type", "SIMULATION"}}));
    CHECK(l.plan.world.robot_length_m == 1.0);
    CHECK(labels(l.plan) == Names{"0"});
    CHECK(goal(l.plan, 0) == Vec2(3.2, 4.54));
    CHECK(l.plan.steps[0].commands[0].start_spacing == Vec2(10, 5));
    CHECK(l.kinds == (Names{"robot_setting_ignored", "setting_ignored"}));
  }
}
