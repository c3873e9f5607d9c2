// The CMDL parser on text: what it reads into the script, and the diagnostics it
// renders (whole, carets included).

#include "cohort/mlab/cmdl/parser.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <variant>

using namespace cohort::mlab::cmdl;
using cohort::support::Diagnostics;
using cohort::runtime::MissionCommand;

namespace {

struct Parsed {
  bool ok = false;
  Script script;
  Diagnostics diags;
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.ok = parse_script(text, "m.cmdl", &p.script, p.diags);
  return p;
}

template <typename T>
std::vector<const T*> statements(const Script& s) {
  std::vector<const T*> out;
  for (const auto& st : s.statements)
    if (const auto* t = std::get_if<T>(&st)) out.push_back(t);
  return out;
}

}  // namespace

TEST_CASE("CMDL keywords are case-insensitive and a comment runs to the end of its line") {
  const Parsed p = parse("mission name \"Lab\" -- the name\n"
                         "Overlay lab.ovl\n"
                         "set show-trails on -- trails\n"
                         "SET HIGHLIGHT-REPELLING-OBSTACLES\n"
                         "create-obstacles\n"
                         "command list:\n"
                         " 0. unit all start P\n"
                         " 1. quit\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  REQUIRE(statements<MissionName>(p.script).size() == 1);
  CHECK(statements<MissionName>(p.script)[0]->name.text == "Lab");
  CHECK(statements<MissionName>(p.script)[0]->name.quoted);
  CHECK(statements<OverlayFile>(p.script)[0]->path.text == "lab.ovl");
  const auto sets = statements<Set>(p.script);
  REQUIRE(sets.size() == 2);
  CHECK(sets[0]->name.text == "show-trails");
  CHECK(sets[0]->value->word.text == "on");
  CHECK_FALSE(sets[0]->value->number);
  CHECK_FALSE(sets[1]->value);
  CHECK(statements<CreateObstacles>(p.script).size() == 1);
  REQUIRE(p.script.command_list);
  CHECK(p.script.command_list->line == 6);
  REQUIRE(p.script.steps.size() == 2);
  CHECK(p.script.steps[0].commands[0].verb == MissionCommand::start);
  CHECK(p.script.steps[1].commands[0].verb == MissionCommand::quit);
}

TEST_CASE("NEW-ROBOT's words and parameter list may span lines with comments between") {
  const Parsed p = parse("NEW-ROBOT slow-robot\n"
                         "   -- \"~robot/mission/src/robot/robot\"\n"
                         "   robot\n"
                         "   \"green\"\n"
                         "   (\n"
                         "     avoid_obstacle_sphere = 1.25,\n"
                         "--   navigation_noise_gain = 0,\n"
                         "     robot_type = \"DRV1\", kind = HUMMER,\n"
                         "     max_velocity=0.1\n"
                         "   )\n"
                         "NEW-ROBOT blue \"mlab-2.0-robot\" blue \"\" ( tty_num = 0, )\n"
                         "NEW-ROBOT bare robot\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  const auto robots = statements<NewRobot>(p.script);
  REQUIRE(robots.size() == 3);
  const NewRobot& slow = *robots[0];
  CHECK(slow.name.text == "slow-robot");
  CHECK(slow.executable.text == "robot");
  CHECK_FALSE(slow.executable.quoted);
  CHECK(slow.colour->text == "green");
  CHECK_FALSE(slow.host);
  REQUIRE(slow.parameters.size() == 4);
  CHECK(slow.parameters[0].key.text == "avoid_obstacle_sphere");
  CHECK(*slow.parameters[0].value.number == 1.25);
  CHECK(slow.parameters[0].key.where.line == 6);
  CHECK(slow.parameters[1].value.word.text == "DRV1");
  CHECK(slow.parameters[1].value.word.quoted);
  CHECK(slow.parameters[2].value.word.text == "HUMMER");
  CHECK_FALSE(slow.parameters[2].value.number);
  CHECK(*slow.parameters[3].value.number == 0.1);
  CHECK(robots[1]->host->text.empty());
  REQUIRE(robots[1]->parameters.size() == 1);  // A comma before ')' is allowed.
  CHECK_FALSE(robots[2]->colour);
}

TEST_CASE("UNIT members are robots and parenthesised sub-units, nested and over lines") {
  const Parsed p = parse("UNIT <scouts> ROBOT (<a> bluerobot (<a-rear> ROBOT))\n"
                         "              (<b> ROBOT\n"
                         "                   ROBOT)\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  const auto units = statements<UnitGroup>(p.script);
  REQUIRE(units.size() == 1);
  const UnitGroup& u = *units[0];
  CHECK(u.name.text == "scouts");
  REQUIRE(u.members.size() == 3);
  CHECK(u.members[0].robot.text == "ROBOT");
  CHECK(u.members[1].subunit == 0);
  CHECK(u.members[2].subunit == 1);
  REQUIRE(u.subunits.size() == 2);
  CHECK(u.subunits[0].name.text == "a");
  CHECK(u.subunits[0].members[0].robot.text == "bluerobot");
  CHECK(u.subunits[0].subunits[0].name.text == "a-rear");
  CHECK(u.subunits[1].members.size() == 2);
  CHECK(u.subunits[1].where.line == 2);
}

TEST_CASE("steps have labels like 2a, commands joined by AND, AND alone on its line, and clauses") {
  const Parsed p = parse("COMMAND LIST:\n"
                         " 0. UNIT scouts START AA-AA1 5 -10\n"
                         " 2a. UNIT scouts-1 OCCUPY ATK-BP1 UNTIL TIMEOUT 10\n"
                         "\tAND\n"
                         "     UNIT scouts-2 OCCUPY OBJ-Tango FORMATION Diamond UNTIL TIMEOUT 20\n"
                         "11. UNIT scouts SWEEPTO PP-1 SPEED = 2.5 TECHNIQUE Bounding PHASE-LINE PL-A\n"
                         "12. UNIT scouts FOLLOW AXIS-Golf SPEED 3 ON-COMPLETION go home FORMATION Line\n"
                         "13. UNIT scouts TELOP AND UNIT others STOP\n"
                         " 5. Quit\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  const auto& steps = p.script.steps;
  REQUIRE(steps.size() == 6);
  CHECK(steps[0].label == "0");
  const Command& start = steps[0].commands[0];
  CHECK(start.unit->text == "scouts");
  CHECK(start.point->text == "AA-AA1");
  CHECK(start.dx->value == 5);
  CHECK(start.dy->value == -10);
  CHECK(steps[1].label == "2a");
  REQUIRE(steps[1].commands.size() == 2);
  CHECK(steps[1].commands[0].timeout->value == 10);
  CHECK(steps[1].commands[1].formation->text == "Diamond");
  CHECK(steps[1].commands[1].timeout->value == 20);
  CHECK(steps[1].commands[1].where.line == 5);
  const Command& sweep = steps[2].commands[0];
  CHECK(sweep.verb == MissionCommand::sweepto);
  CHECK(sweep.speed->value == 2.5);
  CHECK(sweep.technique->text == "Bounding");
  CHECK(sweep.phase_line->text == "PL-A");
  const Command& follow = steps[3].commands[0];
  CHECK(follow.verb == MissionCommand::follow);
  CHECK(follow.on_completion->text == "go home");
  CHECK(follow.formation->text == "Line");
  CHECK(steps[4].commands[0].verb == MissionCommand::telop);
  CHECK(steps[4].commands[1].verb == MissionCommand::stop);
  CHECK(steps[5].label == "5");
  CHECK(steps[5].commands[0].verb_word.text == "Quit");
}

TEST_CASE("an overlay statement in a script is parsed by ODL at the script's own line and column") {
  const Parsed p = parse("OVERLAY \"drv.ovl\"\n"
                         "SP StartPlace* 3.4 1.84  --   Note: x means EAST\n"
                         "                 \t --         y means NORTH\n"
                         "PP Two 1 2\n"
                         "      3\n"
                         "NEW-ROBOT r robot\n");
  INFO(p.diags.render());
  REQUIRE(p.ok);
  const auto measures = statements<OverlayStatement>(p.script);
  REQUIRE(measures.size() == 2);
  const auto& sp = measures[0]->measures.at(0);
  CHECK(sp.name == "StartPlace");
  CHECK(sp.hidden);
  CHECK(sp.line == 2);
  CHECK(sp.column == 1);
  REQUIRE(sp.points.size() == 1);
  CHECK(sp.points[0] == cohort::runtime::Vec2(3.4, 1.84));
  CHECK(*measures[1]->measures.at(0).size == 3);  // The radius on its continuation line.
  CHECK(statements<NewRobot>(p.script).size() == 1);

  const Parsed bad = parse("MISSION NAME \"x\"\n  SP Start 3.4 x\n");
  CHECK_FALSE(bad.ok);
  CHECK(bad.diags.render() ==
        "m.cmdl:2:16: error: unexpected 'x' in the SP statement\n"
        "  SP Start 3.4 x\n"
        "               ^\n");
}

TEST_CASE("the CMDL parser keeps going after an error and reports each at its place") {
  const Parsed p = parse("MISSION NAME\n"
                         "SCENARIO \"s\" extra\n"
                         "UNIT <u> ROBOT\n"
                         "COMMAND LIST:\n"
                         " 0. UNIT u START\n"
                         " 1. UNIT u MOVETO P SPEED x\n"
                         " 2. QUIT\n");
  CHECK_FALSE(p.ok);
  REQUIRE(p.diags.error_count() == 4);
  CHECK(p.diags.all()[0].line == 1);
  CHECK(p.diags.all()[1].line == 2);
  CHECK(p.diags.all()[2].line == 5);
  CHECK(p.diags.all()[3].line == 6);
  // What could be read is kept.
  CHECK(statements<UnitGroup>(p.script).size() == 1);
  REQUIRE(p.script.steps.size() == 3);
  CHECK(p.script.steps[2].commands[0].verb == MissionCommand::quit);
}

TEST_CASE("the CMDL parser stops with a note after kMaxErrors errors") {
  std::string text;
  for (int i = 0; i < kMaxErrors + 5; ++i) text += "FOO\n";
  const Parsed p = parse(text);
  CHECK(p.diags.error_count() == static_cast<std::size_t>(kMaxErrors));
  REQUIRE(p.diags.all().size() == static_cast<std::size_t>(kMaxErrors) + 1);
  CHECK(p.diags.all().back().severity() == cohort::support::Severity::note);
  CHECK(p.diags.all().back().line == kMaxErrors + 1);
  // Errors inside a script's overlay statements count toward the same limit.
  std::string odl;
  for (int i = 0; i < kMaxErrors + 5; ++i) odl += "PP x 1\n";
  const Parsed q = parse(odl);
  CHECK(q.diags.error_count() == static_cast<std::size_t>(kMaxErrors));
  CHECK(q.diags.all().back().message == "too many errors, stopping here");
}

TEST_CASE("an unterminated string and unit name are reported once, with a caret at their start") {
  const Parsed p = parse("MISSION NAME \"Lab\nUNIT <scouts ROBOT\n");
  CHECK_FALSE(p.ok);
  CHECK(p.diags.render() ==
        "m.cmdl:1:14: error: unterminated string: the closing '\"' is missing on this line\n"
        "MISSION NAME \"Lab\n"
        "             ^\n"
        "m.cmdl:2:6: error: unterminated unit name '<scouts': the closing '>' is missing\n"
        "UNIT <scouts ROBOT\n"
        "     ^\n");
}

TEST_CASE("an empty CMDL text parses to an empty script, and a file that cannot be read is an error") {
  const Parsed p = parse("");
  CHECK(p.ok);
  CHECK(p.script.statements.empty());
  CHECK_FALSE(p.script.command_list);
  Script s;
  Diagnostics diags;
  bool unreadable = false;
  CHECK_FALSE(load_script("/nonexistent/m.cmdl", &s, diags, &unreadable));
  CHECK(unreadable);
  REQUIRE(diags.all().size() == 1);
  CHECK(diags.all()[0].message == "cannot read '/nonexistent/m.cmdl': No such file or directory");
}
