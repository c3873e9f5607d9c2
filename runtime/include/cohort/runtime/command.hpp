#pragma once
/// What a controller asks of its vehicle at each step.

#include "cohort/runtime/bounded_list.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"

#include <cstdint>

namespace cohort::runtime {

/// Which half of the command the vehicle should act on.
enum class CommandMode : std::uint8_t {
  velocity,     ///< AuRA: `velocity_mps` (holonomic and synchro-drive robots).
  steer_speed,  ///< UGV: `steer_rad` and `speed_mps` (Ackermann vehicles).
};

enum class Action : std::uint8_t { none, pick_up, drop };

/// A behavior the command came from, for display: its name in the configuration
/// and the gain (AuRA) or vote weight (UGV) it had in this step.
struct ActiveBehavior {
  Label name;
  double gain = 0.0;
};

/// The most behaviors a command reports (more are cut, and counted by the list).
inline constexpr std::size_t kMaxActiveBehaviors = 16;
using ActiveBehaviors = BoundedList<ActiveBehavior, kMaxActiveBehaviors>;

struct Command {
  CommandMode mode = CommandMode::velocity;
  Vec2 velocity_mps = Vec2::Zero();  ///< World-aligned movement vector.
  double steer_rad = 0.0;            ///< Egocentric front-wheel angle, + is a left turn.
  double speed_mps = 0.0;            ///< Forward speed, >= 0.
  Action action = Action::none;
  std::int32_t action_object_id = -1;  ///< Object to pick up; -1: the nearest.
  std::int32_t fsa_state = -1;         ///< For display; -1: no FSA.
  Label fsa_state_name;
  ActiveBehaviors behaviors;           ///< For display: what the current state runs.
};

}  // namespace cohort::runtime
