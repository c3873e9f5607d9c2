#include "cohort/mlab/operator/operator_action.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/runtime/ugv/teleautonomy_speed.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"
#include "cohort/support/text.hpp"
#include "operator_words.hpp"

#include <cmath>
#include <optional>

namespace cohort::mlab {
namespace {

// The heading form's full scale is the UGV teleautonomy speed vote's: `speed 8` asks a
// Hummer for 8 mph.
static_assert(kJoystickFullScaleMph * 0.44704 == runtime::ugv::kTeleautonomyFullSpeedMps);

// A push a little over 1 from rounding ("0.7071 0.7071") still counts as a full push.
constexpr double kPushSlack = 1e-9;

// The words of an action, read in order; errors carry the column of the word.
class Reader {
 public:
  Reader(const std::vector<op::Word>& words, std::size_t text_end_column, OperatorSyntaxError* error)
      : words_(words), end_column_(text_end_column), error_(error) {}

  bool at_end() const { return next_ >= words_.size(); }
  const op::Word* peek() const { return at_end() ? nullptr : &words_[next_]; }
  const op::Word& take() { return words_[next_++]; }
  // Where a missing word would be: after the last one.
  int end_column() const { return static_cast<int>(end_column_); }

  bool fail(const support::DiagnosticKindId& kind, int column, std::string message) {
    if (error_) *error_ = {kind, column, std::move(message)};
    return false;
  }

  // The next word, which `what` needs; false (missing_field) at the end.
  const op::Word* expect(std::string_view action, std::string_view what, std::string_view form) {
    if (at_end()) {
      fail(op::kinds::missing_field, end_column(),
           std::string(action) + " needs " + std::string(what) + ": " + std::string(form));
      return nullptr;
    }
    return &take();
  }

  std::optional<double> number(std::string_view action, std::string_view what, std::string_view form) {
    const op::Word* w = expect(action, what, form);
    if (!w) return std::nullopt;
    double v = 0.0;
    if (w->quoted || !support::parse_finite_number(w->text, &v)) {
      fail(op::kinds::bad_number, w->column,
           std::string(action) + ": " + std::string(what) + " " + support::shortened(w->text) + " is not a number");
      return std::nullopt;
    }
    last_column_ = w->column;
    return v;
  }
  int last_column() const { return last_column_; }

  // Nothing may follow the action.
  bool finish(std::string_view action) {
    if (at_end()) return true;
    const op::Word& w = take();
    return fail(op::kinds::unexpected_word, w.column,
                std::string(action) + " takes nothing more here, found '" + support::shortened(w.text) + "'");
  }

 private:
  const std::vector<op::Word>& words_;
  std::size_t next_ = 0;
  std::size_t end_column_;
  int last_column_ = 1;
  OperatorSyntaxError* error_;
};

constexpr std::string_view kJoystickForms =
    "joystick E N [unit NAME], joystick heading DEG speed MPH [unit NAME] or joystick off [unit NAME]";

// `[unit NAME]` after a joystick.
bool unit_option(Reader& r, std::string_view action, OperatorAction* out) {
  if (r.at_end()) return true;
  const op::Word& w = r.take();
  if (w.quoted || !support::same_text_ignoring_case(w.text, "unit"))
    return r.fail(op::kinds::unexpected_word, w.column,
                  std::string(action) + " takes only 'unit NAME' after it, found '" + support::shortened(w.text) + "'");
  const op::Word* name = r.expect(action, "the unit's name after 'unit'", kJoystickForms);
  if (!name) return false;
  if (!lcmtypes::is_valid_unit_name(name->text))
    return r.fail(op::kinds::bad_unit_name, name->column,
                  std::string(action) + ": unit name '" + support::shortened(name->text) +
                      "' has characters a team channel cannot carry (letters, digits, '_' and '-', up to " +
                      std::to_string(lcmtypes::kMaxUnitNameLength) + ")");
  out->unit = name->text;
  return r.finish(action);
}

bool parse_joystick(Reader& r, OperatorAction* out) {
  const op::Word* first = r.peek();
  if (first && !first->quoted && support::same_text_ignoring_case(first->text, "off")) {
    r.take();
    out->verb = OperatorVerb::joystick_off;
    return unit_option(r, "joystick off", out);
  }
  out->verb = OperatorVerb::joystick;
  if (first && !first->quoted && support::same_text_ignoring_case(first->text, "heading")) {
    r.take();
    const auto heading = r.number("joystick heading", "the compass heading in degrees", kJoystickForms);
    if (!heading) return false;
    if (*heading < 0.0 || *heading > 360.0)
      return r.fail(op::kinds::out_of_range, r.last_column(),
                    "joystick heading: " + support::shortest_number(*heading) +
                        " is not a compass heading (0 to 360 degrees, 0 north, 90 east)");
    const op::Word* speed_word = r.expect("joystick heading", "'speed MPH' after the heading", kJoystickForms);
    if (!speed_word) return false;
    if (speed_word->quoted || !support::same_text_ignoring_case(speed_word->text, "speed"))
      return r.fail(op::kinds::unexpected_word, speed_word->column,
                    "joystick heading " + support::shortest_number(*heading) + " needs 'speed MPH' next, found '" +
                        support::shortened(speed_word->text) + "'");
    const auto speed = r.number("joystick heading", "the speed in miles per hour", kJoystickForms);
    if (!speed) return false;
    if (*speed < 0.0 || *speed > kJoystickFullScaleMph)
      return r.fail(op::kinds::out_of_range, r.last_column(),
                    "joystick heading: speed " + support::shortest_number(*speed) + " mph is outside 0.." +
                        support::shortest_number(kJoystickFullScaleMph) + " mph (the joystick's full push)");
    out->by_heading = true;
    out->heading_deg = *heading;
    out->speed_mph = *speed;
    out->push = joystick_push(*heading, *speed);
    return unit_option(r, "joystick", out);
  }
  const auto east = r.number("joystick", "the east component", kJoystickForms);
  if (!east) return false;
  const int east_column = r.last_column();
  const auto north = r.number("joystick", "the north component", kJoystickForms);
  if (!north) return false;
  const double length = std::hypot(*east, *north);
  if (length > 1.0 + kPushSlack)
    return r.fail(op::kinds::out_of_range, east_column,
                  "joystick " + support::shortest_number(*east) + " " + support::shortest_number(*north) +
                      ": the push is " + support::rounded_number(length) + ", more than a full push (1)");
  out->push = runtime::Vec2(*east, *north);
  return unit_option(r, "joystick", out);
}

bool parse_personality(Reader& r, OperatorAction* out) {
  out->verb = OperatorVerb::personality;
  constexpr std::string_view form = "personality TRAIT VALUE";
  const op::Word* trait = r.expect("personality", "the trait (a slider's title)", form);
  if (!trait) return false;
  out->name = trait->text;
  const auto value = r.number("personality " + out->name, "the slider's position", form);
  if (!value) return false;
  if (*value < 0.0 || *value > 1.0)
    return r.fail(op::kinds::out_of_range, r.last_column(),
                  "personality " + out->name + ": position " + support::shortest_number(*value) +
                      " is outside 0..1 (0.5 is the middle)");
  out->value = *value;
  return r.finish("personality " + out->name + " " + support::shortest_number(*value));
}

bool parse_param(Reader& r, OperatorAction* out) {
  out->verb = OperatorVerb::param;
  constexpr std::string_view form = "param KEY VALUE [robot ID]";
  const op::Word* key = r.expect("param", "the parameter's key", form);
  if (!key) return false;
  out->name = key->text;
  const auto value = r.number("param " + out->name, "the value", form);
  if (!value) return false;
  out->value = *value;
  const std::string action = "param " + out->name + " " + support::shortest_number(*value);
  if (r.at_end()) return true;
  const op::Word& w = r.take();
  if (w.quoted || !support::same_text_ignoring_case(w.text, "robot"))
    return r.fail(op::kinds::unexpected_word, w.column,
                  action + " takes only 'robot ID' after it, found '" + support::shortened(w.text) + "'");
  const auto id = r.number(action, "the robot's id after 'robot'", form);
  if (!id) return false;
  if (*id < 0.0 || *id != std::floor(*id) || *id > 1e9)
    return r.fail(op::kinds::out_of_range, r.last_column(),
                  action + ": robot " + support::shortest_number(*id) + " is not a robot id (a whole number from 0)");
  out->robot_id = static_cast<std::int32_t>(*id);
  return r.finish(action);
}

}  // namespace

bool acts_on_team(OperatorVerb verb) {
  return verb == OperatorVerb::joystick || verb == OperatorVerb::joystick_off || verb == OperatorVerb::personality ||
         verb == OperatorVerb::param;
}

runtime::Vec2 joystick_push(double heading_deg, double speed_mph) {
  const double h = runtime::deg_to_rad(heading_deg);
  const double length = speed_mph / kJoystickFullScaleMph;
  return {std::sin(h) * length, std::cos(h) * length};
}

bool parse_operator_action(std::string_view text, OperatorAction* out, OperatorSyntaxError* error) {
  std::vector<op::Word> words;
  std::size_t end_column = 1;
  if (!op::split_words(text, &words, &end_column, error)) return false;
  *out = OperatorAction{};
  Reader r(words, end_column, error);
  if (r.at_end())
    return r.fail(op::kinds::missing_action, static_cast<int>(end_column),
                  "no action (joystick, personality, param, continue, pause, resume or step)");
  const op::Word& verb = r.take();
  auto bare = [&](OperatorVerb v, std::string_view name) {
    out->verb = v;
    return r.finish(name);
  };
  if (!verb.quoted) {
    if (support::same_text_ignoring_case(verb.text, "joystick")) return parse_joystick(r, out);
    if (support::same_text_ignoring_case(verb.text, "personality")) return parse_personality(r, out);
    if (support::same_text_ignoring_case(verb.text, "param")) return parse_param(r, out);
    if (support::same_text_ignoring_case(verb.text, "continue")) return bare(OperatorVerb::continue_mission, "continue");
    if (support::same_text_ignoring_case(verb.text, "pause")) return bare(OperatorVerb::pause, "pause");
    if (support::same_text_ignoring_case(verb.text, "resume")) return bare(OperatorVerb::resume, "resume");
    if (support::same_text_ignoring_case(verb.text, "step")) return bare(OperatorVerb::single_step, "step");
  }
  return r.fail(op::kinds::unknown_action, verb.column,
                "unknown action '" + support::shortened(verb.text) +
                    "' (joystick, personality, param, continue, pause, resume or step)");
}

bool parse_operator_action(std::string_view text, OperatorAction* out, std::string* error) {
  OperatorSyntaxError e;
  if (parse_operator_action(text, out, &e)) return true;
  if (error) *error = e.message;
  return false;
}

std::string format_operator_action(const OperatorAction& a) {
  auto n = [](double v) { return support::shortest_number(v); };
  auto unit = [&] { return a.unit.empty() ? std::string() : " unit " + a.unit; };
  switch (a.verb) {
    case OperatorVerb::joystick:
      if (a.by_heading) return "joystick heading " + n(a.heading_deg) + " speed " + n(a.speed_mph) + unit();
      return "joystick " + n(a.push.x()) + " " + n(a.push.y()) + unit();
    case OperatorVerb::joystick_off: return "joystick off" + unit();
    case OperatorVerb::personality: return "personality " + op::written_word(a.name) + " " + n(a.value);
    case OperatorVerb::param:
      return "param " + op::written_word(a.name) + " " + n(a.value) +
             (a.robot_id >= 0 ? " robot " + std::to_string(a.robot_id) : std::string());
    case OperatorVerb::continue_mission: return "continue";
    case OperatorVerb::pause: return "pause";
    case OperatorVerb::resume: return "resume";
    case OperatorVerb::single_step: return "step";
  }
  return {};
}

}  // namespace cohort::mlab
