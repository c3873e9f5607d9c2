#pragma once
/// Conversions between the runtime's structs and their LCM messages. Exact: a double
/// goes through bit for bit, so a controller fed a perception over LCM computes the
/// same command as one fed the original in-process. Decoding into a kept message
/// object reuses its storage, so steady-state conversion does not allocate.

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/runtime/perception.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_pose2.hpp"

namespace cohort::runtime::lcm {

void to_message(const Pose2& pose, lcmt_pose2& out);
Pose2 from_message(const lcmt_pose2& message);

void to_message(const MissionStep& step, lcmt_mission_step& out);
/// Lists longer than the runtime's capacities are cut (and counted by the list).
void from_message(const lcmt_mission_step& message, MissionStep& out);

/// The message's tick is the sender's (not a Perception's): to_message leaves it as it is.
void to_message(const Perception& perception, lcmt_perception& out);
void from_message(const lcmt_perception& message, Perception& out);

/// `perception_time_s` and `perception_tick` are the time and tick of the perception the
/// command answers (lockstep).
void to_message(const Command& command, std::int32_t robot_id, double perception_time_s, std::int64_t perception_tick,
                lcmt_command& out);
void from_message(const lcmt_command& message, Command& out);

}  // namespace cohort::runtime::lcm
