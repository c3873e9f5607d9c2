#pragma once
/// What a robot, the simulator and the console take off the wire: a message that
/// decoded (so its counts match its lists) is still refused if a value in it is out of
/// range: a number that is not finite, a negative radius, time or speed, an enum value
/// this build does not know. Each function returns why, naming the field
/// ("obstacles[3].radius_m is -1"), or an empty string when the message can be taken.
/// Receivers count what they refuse; from_message is only ever given what passes.

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_sim_state.hpp"

#include <string>

namespace cohort::runtime::lcm {

/// Why `message` is refused, or "".
std::string refusal(const lcmt_mission_step& message);
/// Why `message` is refused, or "" (its mission step included).
std::string refusal(const lcmt_perception& message);
/// Why `message` is refused, or "".
std::string refusal(const lcmt_command& message);
/// Why `message` is refused, or "".
std::string refusal(const lcmt_robot_status& message);
/// Why `message` is refused, or "".
std::string refusal(const lcmt_sim_state& message);

/// Robot ids are 0..kMaxRobotId: a larger one is refused wherever a robot id arrives,
/// so that a forged id cannot make a receiver keep a table that large.
inline constexpr int kMaxRobotId = (1 << 20) - 1;

}  // namespace cohort::runtime::lcm
