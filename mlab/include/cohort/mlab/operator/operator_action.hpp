#pragma once
/// The operator's actions (report, section 3), in the one text form every way of
/// giving them shares: a line of an `--operator` script after its `at T`, the words
/// of `mlab send`, and the web console's controls. docs/operator.md is the reference.
///
///   joystick E N [unit NAME]                  the stick pushed east E, north N (|(E, N)| <= 1)
///   joystick heading DEG speed MPH [unit NAME] a compass heading and a speed (a Hummer's operator)
///   joystick off [unit NAME]                  the stick released (a zero vector)
///   personality TRAIT VALUE                   a personality slider to VALUE, 0..1 (0.5 the middle)
///   param KEY VALUE [robot ID]                one parameter of every robot, or of robot ID
///   continue                                  the mission goes on past the step that waits for it
///   pause | resume | step                     the run's pacing (the console's)
///
/// Words are case-insensitive and separated by blanks; a TRAIT or KEY with blanks in
/// it is written in double quotes; `#` starts a comment.

#include "cohort/runtime/geometry.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace cohort::mlab {

/// What an action does.
enum class OperatorVerb : std::uint8_t {
  joystick,      ///< The stick held at a vector (by components or by heading and speed).
  joystick_off,  ///< The stick released.
  personality,   ///< A personality slider moved.
  param,         ///< One parameter set.
  continue_mission,  ///< `continue`: the mission goes on past the step that waits for the operator.
  pause,         ///< `pause`, the run's pacing: simulated time stops.
  resume,        ///< `resume`, the run's pacing: simulated time goes on.
  single_step,   ///< `step`, the run's pacing: one tick, then paused.
};

/// A joystick at full push in the heading form: `speed MPH` runs from 0 to this
/// (a push of 1). Under UGV the teleautonomy speed vote is the push times the same
/// full scale (runtime::kTeleautonomyFullSpeedMps), so the vehicle is asked for
/// exactly the speed the operator gave.
inline constexpr double kJoystickFullScaleMph = 10.0;

/// One action, as parsed. Only the fields of its verb mean anything.
struct OperatorAction {
  OperatorVerb verb = OperatorVerb::continue_mission;
  /// joystick: the push, east and north (world frame, no unit), length <= 1. In the
  /// heading form it is computed from heading_deg and speed_mph (joystick_push).
  runtime::Vec2 push = runtime::Vec2::Zero();
  /// joystick: given as `heading DEG speed MPH` (and written back so).
  bool by_heading = false;
  double heading_deg = 0.0;  ///< Compass degrees, 0 north, 90 east, [0, 360].
  double speed_mph = 0.0;    ///< 0 .. kJoystickFullScaleMph.
  /// joystick, joystick off: the unit it steers as the script names it; "" the whole team.
  std::string unit;
  /// personality: the trait (the slider's title); param: the parameter key.
  std::string name;
  /// personality: the slider's position, 0..1; param: the value, in the key's unit.
  double value = 0.0;
  /// param: the robot (a plan id, as `mlab check` numbers them); -1 every robot.
  std::int32_t robot_id = -1;
  /// Where it came from, for the log and the progress line ("box.op:3", "send
  /// host:pid:n", "console"); not part of its words.
  std::string origin;

  friend bool operator==(const OperatorAction&, const OperatorAction&) = default;
};

/// True for the verbs that act on the robots (joystick, personality, param).
bool acts_on_team(OperatorVerb verb);

/// A syntax error in an action's text.
struct OperatorSyntaxError {
  support::DiagnosticKindId kind;  ///< An entry of the operator catalogue (diagnostic_kinds.hpp).
  int column = 1;                  ///< 1-based, in the text given.
  std::string message;             ///< Names the action and the field.
};

/// Parses one action from `text` (a whole action, nothing else but blanks and a
/// comment). False with the first error in `error`; `out` is then unspecified.
bool parse_operator_action(std::string_view text, OperatorAction* out, OperatorSyntaxError* error);
/// The same with the error's message only.
bool parse_operator_action(std::string_view text, OperatorAction* out, std::string* error);

/// The action in its words, lowercase, numbers written shortest
/// ("joystick 0 -1 unit scouts"); parse_operator_action reads it back equal (origin aside).
std::string format_operator_action(const OperatorAction& action);

/// The one place a compass heading and a speed become the joystick's push: direction
/// (sin h, cos h) east and north, length speed_mph / kJoystickFullScaleMph.
runtime::Vec2 joystick_push(double heading_deg, double speed_mph);

}  // namespace cohort::mlab
