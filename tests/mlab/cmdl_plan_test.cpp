// make_plan on scripts and overlays served from memory: how names, points, robots,
// units and steps resolve, and what is left out of the plan with a warning.

#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"
#include "cohort/mlab/cmdl/parser.hpp"
#include "cohort/mlab/describe_plan.hpp"
#include "cohort/mlab/make_plan.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

using namespace cohort::mlab;
using cohort::support::Diagnostics;
using cohort::runtime::FormationShape;
using cohort::runtime::MissionCommand;
using cohort::runtime::Vec2;

namespace {

const char* kOverlay =
    "CONTROL MEASURES:\n"
    "PP Charlie 50 400\n"
    "PP Split* 500 170 4\n"
    "BP Rec-1 470 260 8\n"
    "AA AA1 0 200  50 200  50 160  0 160\n"
    "AXIS Golf 200 300 600 300 150\n"
    "PP Gamma1 520 300\n";

struct Planned {
  bool ok = false;
  Plan plan;
  Diagnostics diags;
  std::vector<std::string> kinds;  // The kind id of every diagnostic, in order.
};

// Plans `text` as the script missions/m.cmdl, with missions/world.ovl (and only it) on "disk".
Planned plan_of(const std::string& text, std::map<std::string, std::string> files = {}) {
  if (files.empty()) files["missions/world.ovl"] = kOverlay;
  Planned p;
  cmdl::Script script;
  REQUIRE(cmdl::parse_script(text, "missions/m.cmdl", &script, p.diags));
  PlanOptions options;
  options.read_file = [files](const std::string& path, std::string* out, std::string* error) {
    const auto it = files.find(path);
    if (it == files.end()) {
      *error = "No such file or directory";
      return false;
    }
    *out = it->second;
    return true;
  };
  p.ok = make_plan(script, options, &p.plan, p.diags);
  for (const auto& d : p.diags.all()) {
    const auto* k = cmdl::kind_of(d);
    p.kinds.push_back(k != nullptr ? std::string(k->name) : "?" + d.message);
  }
  return p;
}

const std::string kHead = "OVERLAY world.ovl\nUNIT <scouts> (<a> ROBOT ROBOT) (<b> ROBOT)\nCOMMAND LIST:\n"
                          " 0. UNIT scouts START Charlie 0 20\n";

}  // namespace

TEST_CASE("the overlay is found beside the script, and the script's own measures come after its") {
  const Planned p = plan_of("OVERLAY world.ovl\nSP Home* 1 2\nUNIT <u> ROBOT\nCOMMAND LIST:\n 0. UNIT u START Home\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  CHECK(p.plan.overlay_path == "missions/world.ovl");
  REQUIRE(p.plan.overlay.measures.size() == 7);
  CHECK(p.plan.overlay.measures.back().name == "Home");
  CHECK(p.plan.steps[0].commands[0].waypoints == std::vector<Vec2>{Vec2(1, 2)});

  const Planned missing = plan_of("OVERLAY nowhere.ovl\nUNIT <u> ROBOT\nCOMMAND LIST:\n 0. UNIT u START Home\n");
  CHECK_FALSE(missing.ok);
  // One error at the OVERLAY line; the points are not also reported unknown.
  CHECK(missing.kinds == std::vector<std::string>{"cannot_read_overlay"});
  CHECK(missing.diags.all()[0].message == "cannot read overlay 'missions/nowhere.ovl': No such file or directory");
  CHECK(missing.diags.all()[0].column == 9);
}

TEST_CASE("points resolve as KIND-name, as a bare name of any kind, and as a name under another kind") {
  const Planned p = plan_of(kHead + " 1. UNIT scouts MOVETO PP-CHARLIE\n 2. UNIT scouts MOVETO Split\n"
                                    " 3. UNIT scouts MOVETO rec-1\n 4. UNIT scouts MOVETO AA-AA1\n"
                                    " 5. UNIT scouts MOVETO AXIS-Gamma1\n 6. UNIT scouts FOLLOW AXIS-Golf\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  const auto goal = [&](std::size_t step) { return p.plan.steps[step].commands[0].waypoints; };
  CHECK(goal(1) == std::vector<Vec2>{Vec2(50, 400)});
  CHECK(goal(2) == std::vector<Vec2>{Vec2(500, 170)});
  CHECK(p.plan.steps[2].commands[0].point_radius_m == 4);
  CHECK(goal(3) == std::vector<Vec2>{Vec2(470, 260)});
  CHECK(goal(4) == std::vector<Vec2>{Vec2(25, 180)});  // The centre of the area.
  CHECK(goal(5) == std::vector<Vec2>{Vec2(520, 300)});
  CHECK(goal(6) == (std::vector<Vec2>{Vec2(200, 300), Vec2(600, 300)}));  // FOLLOW: the route's points.
  CHECK(p.plan.steps[6].commands[0].point_radius_m == 0);                  // An AXIS has a width.
  CHECK(p.kinds == std::vector<std::string>{"point_of_other_kind"});

  const Planned bad = plan_of(kHead + " 1. UNIT scouts MOVETO PP-Split2\n");
  CHECK_FALSE(bad.ok);
  CHECK(bad.kinds == std::vector<std::string>{"unknown_point"});
}

TEST_CASE("robots are numbered in the order UNIT names them, and units hold every robot below them") {
  const Planned p = plan_of("OVERLAY world.ovl\nNEW-ROBOT blue \"mlab-2.0-robot\" blue \"\" (base_velocity = 5)\n"
                            "UNIT <all> ROBOT (<a> blue blue) (<b> (<b1> ROBOT) blue)\n"
                            "COMMAND LIST:\n 0. UNIT all START Charlie 0 20\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  REQUIRE(p.plan.kinds.size() == 2);
  CHECK(p.plan.kinds[0].name == "blue");
  CHECK(p.plan.kinds[0].parameters == std::vector<std::pair<std::string, double>>{{"base_velocity", 5}});
  CHECK(p.plan.kinds[1].name == "ROBOT");
  CHECK(p.plan.kinds[1].executable == "ROBOT");
  REQUIRE(p.plan.robots.size() == 5);
  CHECK(p.plan.robots[0].name == "all-1");
  CHECK(p.plan.robots[0].kind == 1);
  CHECK(p.plan.robots[2].name == "a-2");
  CHECK(p.plan.robots[3].name == "b1-1");
  CHECK(p.plan.robots[4].name == "b-1");
  REQUIRE(p.plan.units.size() == 4);  // all, a, b, b1: each unit before its sub-units.
  CHECK(p.plan.units[0].members == std::vector<std::int32_t>{0, 1, 2, 3, 4});
  CHECK(p.plan.units[2].name == "b");
  CHECK(p.plan.units[2].members == std::vector<std::int32_t>{3, 4});
  CHECK(p.plan.units[3].parent == std::optional<std::size_t>(2));
  CHECK(p.plan.units[0].subunits == std::vector<std::size_t>{1, 2});
  CHECK(p.plan.find_unit("B1") == std::optional<std::size_t>(3));
  CHECK_FALSE(p.plan.find_unit("c"));
}

TEST_CASE("commands mlab does not carry out are left out of their step, with a warning each") {
  const Planned p = plan_of(kHead + " 1. UNIT scouts TELOP\n 2. UNIT a START Split AND UNIT b MOVETO Split\n"
                                    " 3. UNIT scouts MOVETO Split TECHNIQUE Bounding PHASE-LINE Gamma\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  REQUIRE(p.plan.steps.size() == 4);
  CHECK(p.plan.steps[1].commands.empty());  // TELOP: the step stays, with nothing to do.
  REQUIRE(p.plan.steps[2].commands.size() == 1);
  CHECK(p.plan.steps[2].commands[0].command == MissionCommand::moveto);
  CHECK(p.plan.steps[3].commands[0].technique == "Bounding");
  CHECK(p.kinds == (std::vector<std::string>{"telop_skipped", "start_again", "technique_ignored", "phase_line_ignored"}));
}

TEST_CASE("SWEEPTO sweeps unless told a formation, and clauses carry their values") {
  const Planned p = plan_of(kHead + " 1. UNIT scouts SWEEPTO Split\n 2. UNIT scouts SWEEPTO Split FORMATION wedge\n"
                                    " 3. UNIT a OCCUPY Split UNTIL TIMEOUT 12.5 SPEED = 3 FORMATION line-left\n"
                                    " 4. UNIT scouts MOVETO Split\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  CHECK(p.plan.steps[0].commands[0].start_spacing == Vec2(0, 20));
  CHECK(p.plan.steps[1].commands[0].formation == FormationShape::sweep);
  CHECK(p.plan.steps[2].commands[0].formation == FormationShape::wedge);
  const PlanCommand& occupy = p.plan.steps[3].commands[0];
  CHECK(occupy.timeout_s == 12.5);
  CHECK(occupy.speed_mps == 3);
  CHECK(occupy.formation == FormationShape::line_left);
  CHECK_FALSE(p.plan.steps[4].commands[0].formation);  // The unit keeps its last one.
}

TEST_CASE("a command for robots no earlier START placed is an error, and so are robots never placed") {
  const Planned p = plan_of("OVERLAY world.ovl\nUNIT <scouts> (<a> ROBOT) (<b> ROBOT)\nUNIT <spare> ROBOT\n"
                            "COMMAND LIST:\n 0. UNIT a START Charlie AND UNIT b MOVETO Split\n"
                            " 1. UNIT b START Split\n 2. UNIT scouts MOVETO Split\n");
  CHECK_FALSE(p.ok);
  CHECK(p.kinds == (std::vector<std::string>{"never_placed", "command_before_start"}));
  CHECK(p.diags.all()[0].message ==
        "unit 'spare' has robots that are never placed (spare-1): no START names it or a unit above it");
}

TEST_CASE("the world settings are read with their ranges, and a 64-bit seed keeps every digit") {
  const Planned p = plan_of("OVERLAY world.ovl\nSET OBSTACLE-COVERAGE 2.5\nSET MIN-OBSTACLE-RADIUS 6\n"
                            "SET SEED 18446744073709551615\nset show-trails off\nSET CYCLE-DURATION 0.05\n"
                            "set robot-length 0.8\nCREATE-OBSTACLES\nUNIT <u> ROBOT\nCOMMAND LIST:\n"
                            " 0. UNIT u START Charlie\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  const WorldSettings& w = p.plan.world;
  CHECK(w.create_obstacles);
  CHECK(w.obstacle_coverage_percent == 2.5);
  CHECK(w.min_obstacle_radius_m == 6);
  CHECK(w.max_obstacle_radius_m == 15);
  CHECK(w.seed == 18446744073709551615ull);
  CHECK(w.seed_set);
  CHECK_FALSE(w.show_trails);
  CHECK(w.cycle_duration_s == 0.05);
  CHECK(w.robot_length_m == 0.8);

  const Planned bad = plan_of("OVERLAY world.ovl\nSET SEED 1.5\nSET ROBOT-LENGTH 0\nUNIT <u> ROBOT\n"
                              "COMMAND LIST:\n 0. UNIT u START Charlie SPEED -1\n");
  CHECK_FALSE(bad.ok);
  CHECK(bad.kinds == (std::vector<std::string>{"bad_value", "bad_value", "bad_value"}));
}

TEST_CASE("a plan's description is the same text each time and names every step's goal") {
  const Planned p = plan_of(kHead + " 1. UNIT a MOVETO Split AND UNIT b MOVETO Rec-1\n 2. QUIT\n");
  REQUIRE(p.ok);
  const std::string text = describe_plan(p.plan);
  CHECK(text == describe_plan(p.plan));
  CHECK(text.find("  1. a MOVETO Split at (500, 170) radius 4\n"
                  "    AND b MOVETO Rec-1 at (470, 260) radius 8\n"
                  "  2. QUIT\n") != std::string::npos);
  CHECK(text.rfind("mission: -\nscenario: -\noverlay: missions/world.ovl (6 measures: 3 PP, 1 AA, 1 BP, 1 AXIS)\n", 0) ==
        0);
}
