// Operator scripts (`--operator FILE`): lines by time, the same time in file order,
// comments and blank lines, diagnostics that keep going line by line, a script that
// cannot be read; and the scripted input giving each line once its time has come.

#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/mlab/run/operator_input.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

using namespace cohort::mlab;
namespace kinds = cohort::mlab::op::kinds;

TEST_CASE("a script's lines run by time, lines of the same time in the order written") {
  cohort::support::Diagnostics diags;
  OperatorScript script;
  REQUIRE(parse_operator_script("# the issue's example\n"
                                "at 120   joystick 0.0 -1.0       # east, north\n"
                                "\n"
                                "at 300   joystick off\n"
                                "at 10    personality Aggressiveness 0.9\n"
                                "at 10    param avoid_obstacle_sphere 0.4\n"
                                "at 500   continue",
                                "x.op", &script, diags));
  CHECK(diags.all().empty());
  REQUIRE(script.lines.size() == 5);
  CHECK(script.lines[0].time_s == 10);
  CHECK(script.lines[0].action.verb == OperatorVerb::personality);
  CHECK(script.lines[0].line == 5);
  CHECK(script.lines[0].action.origin == "x.op:5");
  CHECK(script.lines[0].word_columns == std::vector<int>{10, 22, 37});
  CHECK(script.lines[1].action.verb == OperatorVerb::param);
  CHECK(script.lines[2].time_s == 120);
  CHECK(script.lines[3].action.verb == OperatorVerb::joystick_off);
  CHECK(script.lines[4].action.verb == OperatorVerb::continue_mission);
  CHECK(script.lines[4].line == 7);
}

TEST_CASE("a script reports the first error of every line, at the column of the field in the file") {
  cohort::support::Diagnostics diags;
  OperatorScript script;
  CHECK_FALSE(parse_operator_script("at 5 joystick 2 0\nat 6 continue\nat x pause\n  at 7  param k\n", "y.op", &script,
                                    diags));
  REQUIRE(diags.all().size() == 3);
  CHECK(diags.all()[0].kind == kinds::out_of_range);
  CHECK(diags.all()[0].line == 1);
  CHECK(diags.all()[0].column == 15);
  CHECK(diags.all()[1].kind == kinds::bad_time);
  CHECK(diags.all()[1].line == 3);
  CHECK(diags.all()[2].kind == kinds::missing_field);
  CHECK(diags.render(diags.all()[2]) ==
        "y.op:4:16: error: param k needs the value: param KEY VALUE [robot ID]\n  at 7  param k\n               ^\n");
  // The good line is kept.
  REQUIRE(script.lines.size() == 1);
  CHECK(script.lines[0].action.verb == OperatorVerb::continue_mission);
}

TEST_CASE("a script that cannot be read is one error naming the file and the reason") {
  cohort::support::Diagnostics diags;
  OperatorScript script;
  bool unreadable = false;
  CHECK_FALSE(load_operator_script("/nonexistent/box.op", &script, diags, &unreadable));
  CHECK(unreadable);
  REQUIRE(diags.all().size() == 1);
  CHECK(diags.all()[0].kind == kinds::cannot_read_script);
  CHECK(diags.all()[0].message == "cannot read '/nonexistent/box.op': No such file or directory");
}

TEST_CASE("the scripted operator gives each line once mission time reaches it") {
  cohort::support::Diagnostics diags;
  OperatorScript script;
  REQUIRE(parse_operator_script("at 0 joystick 1 0\nat 2.5 joystick off\nat 2.5 continue\nat 9 pause\n", "z.op",
                                &script, diags));
  ScriptedOperator input(std::move(script));
  std::vector<OperatorAction> out;
  input.poll(0.0, &out);
  REQUIRE(out.size() == 1);
  CHECK(out[0].verb == OperatorVerb::joystick);
  input.poll(2.4, &out);
  CHECK(out.size() == 1);
  input.poll(2.5, &out);
  REQUIRE(out.size() == 3);
  CHECK(out[1].verb == OperatorVerb::joystick_off);
  CHECK(out[2].verb == OperatorVerb::continue_mission);
  CHECK_FALSE(input.done());
  input.poll(100.0, &out);
  CHECK(out.size() == 4);
  CHECK(input.done());
  input.poll(200.0, &out);
  CHECK(out.size() == 4);
}
