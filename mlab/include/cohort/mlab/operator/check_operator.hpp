#pragma once
/// Operator actions checked against the mission they are for: the units a joystick
/// names, the robots a param names, the personality's traits and, where mlab knows
/// them, the robots' parameter keys and the traits they declare. A script is checked before the run starts; a
/// live action (`mlab send`, the web console) when it arrives, and refused then.

#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/runtime/params/personality.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab {

/// What actions are checked against.
struct OperatorContext {
  const Plan* plan = nullptr;                           ///< Required.
  const runtime::Personality* personality = nullptr;    ///< The run's; null: it has none.
  /// Every key the robots have, when mlab knows them (every robot is the default
  /// robot); empty: keys, and traits the personality file does not have, are left
  /// to the robots (those that do not have them refuse, and say so).
  std::vector<std::string> parameter_keys;
  /// The traits those robots declare in their CDL (when parameter_keys is not empty).
  std::vector<std::string> robot_traits;
};

/// Why an action does not fit its mission.
struct OperatorMismatch {
  support::DiagnosticKindId kind;  ///< A mission-stage kind of the operator catalogue.
  std::size_t word = 0;            ///< Which of the action's words it is about (0: the verb).
  std::string message;
};

/// Nothing when `action` fits the mission; otherwise the first mismatch.
std::optional<OperatorMismatch> check_operator_action(const OperatorAction& action, const OperatorContext& context);

/// Checks every line of `script` (its diagnostics point at the field); false when any
/// does not fit.
bool check_operator_script(const OperatorScript& script, const OperatorContext& context, support::Diagnostics& diags);

}  // namespace cohort::mlab
