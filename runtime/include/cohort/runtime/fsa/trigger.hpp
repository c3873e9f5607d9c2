#pragma once
/// Perceptual triggers: the conditions on an FSA's transitions (temporal sequencing,
/// report section 4), evaluated each cycle against the robot's perception.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/runtime/perception.hpp"

#include <cstdint>
#include <string>

namespace cohort::runtime {

enum class TriggerKind : std::uint8_t {
  immediate,     ///< Always fires.
  at_goal,       ///< Within distance_m of the goal (the mission's, or a fixed one).
  detect,        ///< An object of the kind/colour is in view.
  near,          ///< An object of the kind/colour is within distance_m (centre to centre).
  holding,       ///< The robot holds an object of the kind.
  lost,          ///< The robot neither holds nor sees an object of the kind/colour.
  timeout,       ///< timeout_s have passed since the state was entered.
  mission_step,  ///< The console sent a new mission step with this command.
  custom,        ///< A caller-supplied function (for compiled configurations).
};

/// A trigger and its arguments. Empty `kind` or `colour` filters match anything.
struct Trigger {
  TriggerKind kind = TriggerKind::immediate;
  Label object_kind;
  Label colour;
  double distance_m = 0.0;
  double timeout_s = 0.0;
  bool use_mission_goal = true;  ///< at_goal: the mission step's goal; else `goal_m`.
  Vec2 goal_m = Vec2::Zero();
  MissionCommand command = MissionCommand::moveto;
  /// mission_step: only a step that arrived after the state was entered fires (so a
  /// robot back in its wait state does not restart the step it has just finished).
  bool new_step_only = true;
  bool negate = false;  ///< Fires when the condition does NOT hold.
  bool (*custom)(const Perception&, const void* context) = nullptr;
  const void* custom_context = nullptr;
};

/// What the FSA knows about the current state when it evaluates a trigger.
struct TriggerContext {
  double state_entered_s = 0.0;            ///< Perception time at entry.
  std::int32_t step_index_at_entry = -1;   ///< The mission step current at entry.
};

/// Checks a trigger's arguments (distances >= 0, timeout >= 0, a custom function).
bool validate(const Trigger& trigger, std::string* error);

/// Evaluates `trigger` now. Never allocates; a non-finite input never fires.
bool evaluate(const Trigger& trigger, const Perception& perception, const TriggerContext& context);

/// Convenience constructors for the standard triggers.
Trigger immediate();
Trigger at_goal(double radius_m);
Trigger detect(std::string_view object_kind, std::string_view colour = {});
Trigger near(std::string_view object_kind, double distance_m, std::string_view colour = {});
Trigger holding(std::string_view object_kind);
Trigger lost(std::string_view object_kind, std::string_view colour = {});
Trigger timeout(double seconds);
Trigger mission_step(MissionCommand command);
Trigger negated(Trigger trigger);

}  // namespace cohort::runtime
