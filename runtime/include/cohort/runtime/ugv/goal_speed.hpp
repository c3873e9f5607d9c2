#pragma once
/// goal-speed: the UGV behavior that votes a cruise speed, slowing linearly into
/// the goal and stopping on it.
///
/// The ramp runs from cruise at the slow-down radius toward 0 at the goal itself and
/// is cut to 0 at the success radius. (A ramp reaching 0 at the success radius would
/// make the vehicle creep toward it for ever and never arrive.)

#include "cohort/runtime/geometry.hpp"

#include <string>

namespace cohort::runtime::ugv {

class SpeedArbiter;

struct GoalSpeedConfig {
  double cruise_speed_mps = 3.0;    ///< Speed away from the goal, >= 0.
  double slow_down_radius_m = 10.0; ///< Slowing starts at this distance, > success_radius_m.
  double success_radius_m = 2.0;    ///< Speed 0 at or inside it, > 0 (a point cannot be reached exactly).
};

/// cruise_speed_mps >= 0, success_radius_m > 0, slow_down_radius_m >
/// success_radius_m, all finite. Messages name "goal_speed.<param> = <value>".
bool validate(const GoalSpeedConfig& config, std::string* error);

struct GoalSpeedResult {
  double speed_vote_mps = 0.0;  ///< 0 if d <= success, else cruise * min(1, d / slow_down); clipped to [0, max].
  double distance_m = 0.0;      ///< From the robot to the goal.
  bool at_goal = false;         ///< d <= success_radius_m.
  bool input_valid = true;      ///< False for non-finite inputs: the vote is 0 (stop).
};

/// Pure.
GoalSpeedResult goal_speed(const GoalSpeedConfig& config, const Vec2& robot_m, const Vec2& goal_m,
                           double max_speed_mps);

/// The same with the arbiter's max speed, and casts the vote as "goal_speed".
GoalSpeedResult goal_speed(const GoalSpeedConfig& config, const Vec2& robot_m, const Vec2& goal_m,
                           SpeedArbiter& arbiter);

}  // namespace cohort::runtime::ugv
