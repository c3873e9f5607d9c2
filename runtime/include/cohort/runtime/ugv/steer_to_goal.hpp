#pragma once
/// steer-to-goal: the UGV behavior that votes to steer toward a goal point.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/ugv/votes.hpp"

#include <string>

namespace cohort::runtime::ugv {

class TurnArbiter;

struct SteerToGoalConfig {
  double weight = 1.0;      ///< The behavior's vote weight, >= 0.
  /// Spread of its Gaussian vote, >= 0: 0.25 rad (about 14 degrees), broad enough
  /// that an arc just clear of an obstacle still gets half the vote.
  double sigma_rad = 0.25;
};

/// weight and sigma_rad finite and >= 0. Messages name "steer_to_goal.<param> = <value>".
bool validate(const SteerToGoalConfig& config, std::string* error);

struct SteerToGoalResult {
  double steer_rad = 0.0;            ///< wrap(direction to goal - heading), clipped to +-max_steer; + left.
  double goal_direction_rad = 0.0;   ///< World direction from the robot to the goal.
  double distance_m = 0.0;           ///< From the robot to the goal.
  bool at_goal = false;              ///< The robot is exactly on the goal: no preferred direction, value 0.
  bool input_valid = true;           ///< False for non-finite inputs: steer 0, vote weight 0.
  GaussianVote vote;                 ///< Centre steer_rad, value 1 (0 at the goal), the config's weight and sigma.
};

/// steer = clip(wrap(direction_of(goal - Rpos) - Rdir), +-max_steer_rad). Pure.
SteerToGoalResult steer_to_goal(const SteerToGoalConfig& config, const Pose2& robot, const Vec2& goal_m,
                                double max_steer_rad);

/// The same with the arbiter's limit, and casts the vote (not when invalid).
SteerToGoalResult steer_to_goal(const SteerToGoalConfig& config, const Pose2& robot, const Vec2& goal_m,
                                TurnArbiter& arbiter);

}  // namespace cohort::runtime::ugv
