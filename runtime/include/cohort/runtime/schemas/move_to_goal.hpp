#pragma once
/// move-to-goal: the AuRA motor schema that attracts a robot to a point.

#include "cohort/runtime/geometry.hpp"

#include <string>

namespace cohort::runtime {

/// MissionLab's profile is a unit vector until the goal is reached; TeamBots' is
/// linear between the success radius and a controlled-zone radius.
enum class GoalProfile { unit, linear };

struct MoveToGoalConfig {
  double success_radius_m = 5.0;     ///< Zero output within it (move_to_goal_success_radius).
  GoalProfile profile = GoalProfile::unit;
  double controlled_zone_m = 10.0;   ///< Linear profile only: magnitude 1 at and beyond.
};

/// success_radius_m >= 0; for the linear profile controlled_zone_m > success_radius_m.
bool validate(const MoveToGoalConfig& config, std::string* error);

/// `goal_offset_m`: from the robot to the goal. Unit profile: the unit vector toward
/// the goal while it is farther than the success radius, else zero. Linear profile:
/// that direction with magnitude (d - success) / (controlled - success), capped at 1.
Vec2 move_to_goal(const MoveToGoalConfig& config, const Vec2& goal_offset_m);

}  // namespace cohort::runtime
