// The operator's actions in their words (docs/operator.md): what each form parses to,
// that the formatter writes the same words back, and every error with its kind, its
// column and a message that names the field.

#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/mlab/operator/operator_action.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace cohort::mlab;
namespace kinds = cohort::mlab::op::kinds;

namespace {

OperatorAction parsed(const std::string& text) {
  OperatorAction a;
  OperatorSyntaxError e;
  INFO(text);
  const bool ok = parse_operator_action(text, &a, &e);
  INFO(e.message);
  REQUIRE(ok);
  return a;
}

OperatorSyntaxError error_of(const std::string& text) {
  OperatorAction a;
  OperatorSyntaxError e;
  INFO(text);
  REQUIRE_FALSE(parse_operator_action(text, &a, &e));
  return e;
}

}  // namespace

TEST_CASE("joystick E N is the push east and north, for the whole team or one unit") {
  const OperatorAction a = parsed("joystick 0.0 -1.0");
  CHECK(a.verb == OperatorVerb::joystick);
  CHECK(a.push.x() == 0.0);
  CHECK(a.push.y() == -1.0);
  CHECK(a.unit.empty());
  CHECK_FALSE(a.by_heading);
  const OperatorAction u = parsed("joystick 0.6 0.8 unit scouts");
  CHECK(u.push.x() == 0.6);
  CHECK(u.push.y() == 0.8);
  CHECK(u.unit == "scouts");
}

TEST_CASE("joystick off releases the stick, for the whole team or one unit") {
  CHECK(parsed("joystick off").verb == OperatorVerb::joystick_off);
  const OperatorAction u = parsed("JOYSTICK OFF UNIT alpha-2");
  CHECK(u.verb == OperatorVerb::joystick_off);
  CHECK(u.unit == "alpha-2");
}

TEST_CASE("joystick heading DEG speed MPH is a compass heading and a speed over the full scale") {
  const OperatorAction east = parsed("joystick heading 90 speed 10");
  CHECK(east.by_heading);
  CHECK(east.heading_deg == 90.0);
  CHECK(east.speed_mph == 10.0);
  CHECK(east.push.x() == Approx(1.0));
  CHECK(east.push.y() == Approx(0.0).margin(1e-12));
  const OperatorAction north = parsed("joystick heading 0 speed 5 unit hummers");
  CHECK(north.push.x() == Approx(0.0).margin(1e-12));
  CHECK(north.push.y() == Approx(0.5));
  CHECK(north.unit == "hummers");
  const cohort::runtime::Vec2 sw = joystick_push(225, 4);
  CHECK(sw.x() == Approx(-0.4 * std::sqrt(0.5)));
  CHECK(sw.y() == Approx(-0.4 * std::sqrt(0.5)));
}

TEST_CASE("personality, param and the bare actions parse to their fields") {
  const OperatorAction p = parsed("personality Aggressiveness 0.9");
  CHECK(p.verb == OperatorVerb::personality);
  CHECK(p.name == "Aggressiveness");
  CHECK(p.value == 0.9);
  const OperatorAction q = parsed("personality \"Safety Margin\" 0");
  CHECK(q.name == "Safety Margin");
  const OperatorAction k = parsed("param avoid_obstacle_sphere 0.4");
  CHECK(k.verb == OperatorVerb::param);
  CHECK(k.name == "avoid_obstacle_sphere");
  CHECK(k.value == 0.4);
  CHECK(k.robot_id == -1);
  CHECK(parsed("param navigation_avoid_past_gain 0 robot 3").robot_id == 3);
  CHECK(parsed("continue").verb == OperatorVerb::continue_mission);
  CHECK(parsed("  pause  # a comment").verb == OperatorVerb::pause);
  CHECK(parsed("Resume").verb == OperatorVerb::resume);
  CHECK(parsed("step").verb == OperatorVerb::single_step);
}

TEST_CASE("format_operator_action writes the words that parse back to the same action") {
  for (const std::string text :
       {"joystick 0 -1", "joystick 0.25 0.5 unit scouts", "joystick heading 135 speed 7.5 unit hummers",
        "joystick off", "joystick off unit scouts", "personality Aggressiveness 0.9",
        "personality \"Safety Margin\" 0.5", "param avoid_obstacle_sphere 0.4", "param x 1e-07 robot 12", "continue",
        "pause", "resume", "step"}) {
    INFO(text);
    const OperatorAction a = parsed(text);
    CHECK(format_operator_action(a) == text);
    CHECK(parsed(format_operator_action(a)) == a);
  }
  CHECK(format_operator_action(parsed("JOYSTICK  0.50   -0.0  UNIT scouts")) == "joystick 0.5 0 unit scouts");
}

TEST_CASE("an action's errors carry their kind, the column of the field and its name") {
  struct Case {
    const char* text;
    cohort::support::DiagnosticKindId kind;
    int column;
    const char* message;
  };
  const Case cases[] = {
      {"", kinds::missing_action, 1, "no action (joystick, personality, param, continue, pause, resume or step)"},
      {"jump 1", kinds::unknown_action, 1,
       "unknown action 'jump' (joystick, personality, param, continue, pause, resume or step)"},
      {"joystick", kinds::missing_field, 9,
       "joystick needs the east component: joystick E N [unit NAME], joystick heading DEG speed MPH [unit NAME] or "
       "joystick off [unit NAME]"},
      {"joystick 0.5", kinds::missing_field, 13,
       "joystick needs the north component: joystick E N [unit NAME], joystick heading DEG speed MPH [unit NAME] or "
       "joystick off [unit NAME]"},
      {"joystick east 1", kinds::bad_number, 10, "joystick: the east component east is not a number"},
      {"joystick 0.9 0.9", kinds::out_of_range, 10, "joystick 0.9 0.9: the push is 1.27279, more than a full push (1)"},
      {"joystick 0 1 team x", kinds::unexpected_word, 14, "joystick takes only 'unit NAME' after it, found 'team'"},
      {"joystick 0 1 unit", kinds::missing_field, 18,
       "joystick needs the unit's name after 'unit': joystick E N [unit NAME], joystick heading DEG speed MPH [unit "
       "NAME] or joystick off [unit NAME]"},
      {"joystick off unit a/b", kinds::bad_unit_name, 19,
       "joystick off: unit name 'a/b' has characters a team channel cannot carry (letters, digits, '_' and '-', up "
       "to 31)"},
      {"joystick off unit a b", kinds::unexpected_word, 21, "joystick off takes nothing more here, found 'b'"},
      {"joystick heading 400 speed 2", kinds::out_of_range, 18,
       "joystick heading: 400 is not a compass heading (0 to 360 degrees, 0 north, 90 east)"},
      {"joystick heading 90 fast 2", kinds::unexpected_word, 21,
       "joystick heading 90 needs 'speed MPH' next, found 'fast'"},
      {"joystick heading 90 speed 12", kinds::out_of_range, 27,
       "joystick heading: speed 12 mph is outside 0..10 mph (the joystick's full push)"},
      {"personality Aggressiveness", kinds::missing_field, 27,
       "personality Aggressiveness needs the slider's position: personality TRAIT VALUE"},
      {"personality Aggressiveness 1.5", kinds::out_of_range, 28,
       "personality Aggressiveness: position 1.5 is outside 0..1 (0.5 is the middle)"},
      {"personality Aggressiveness high", kinds::bad_number, 28,
       "personality Aggressiveness: the slider's position high is not a number"},
      {"personality \"Safety", kinds::unterminated_quote, 13, "the quoted word has no closing '\"'"},
      {"param", kinds::missing_field, 6, "param needs the parameter's key: param KEY VALUE [robot ID]"},
      {"param gain nan", kinds::bad_number, 12, "param gain: the value nan is not a number"},
      {"param gain 1 robot 1.5", kinds::out_of_range, 20,
       "param gain 1: robot 1.5 is not a robot id (a whole number from 0)"},
      {"param gain 1 unit x", kinds::unexpected_word, 14, "param gain 1 takes only 'robot ID' after it, found 'unit'"},
      {"continue now", kinds::unexpected_word, 10, "continue takes nothing more here, found 'now'"},
  };
  for (const auto& c : cases) {
    INFO(c.text);
    const OperatorSyntaxError e = error_of(c.text);
    CHECK(e.kind == c.kind);
    CHECK(e.column == c.column);
    CHECK(e.message == c.message);
  }
}

TEST_CASE("the string form of parse_operator_action gives the message alone") {
  OperatorAction a;
  std::string error;
  CHECK_FALSE(parse_operator_action("param", &a, &error));
  CHECK(error == "param needs the parameter's key: param KEY VALUE [robot ID]");
}

TEST_CASE("only joystick, personality and param act on the robots") {
  CHECK(acts_on_team(OperatorVerb::joystick));
  CHECK(acts_on_team(OperatorVerb::joystick_off));
  CHECK(acts_on_team(OperatorVerb::personality));
  CHECK(acts_on_team(OperatorVerb::param));
  CHECK_FALSE(acts_on_team(OperatorVerb::continue_mission));
  CHECK_FALSE(acts_on_team(OperatorVerb::pause));
  CHECK_FALSE(acts_on_team(OperatorVerb::resume));
  CHECK_FALSE(acts_on_team(OperatorVerb::single_step));
}
