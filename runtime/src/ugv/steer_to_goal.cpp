#include "cohort/runtime/ugv/steer_to_goal.hpp"

#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const SteerToGoalConfig& c, std::string* error) {
  ConfigCheck check("steer_to_goal", error);
  check.non_negative("weight", c.weight);
  check.non_negative("sigma_rad", c.sigma_rad);
  return check.ok();
}

SteerToGoalResult steer_to_goal(const SteerToGoalConfig& c, const Pose2& robot, const Vec2& goal_m,
                                double max_steer_rad) {
  SteerToGoalResult out;
  out.vote = GaussianVote{0.0, 0.0, c.sigma_rad, 0.0};
  const Vec2 to_goal = goal_m - robot.position_m;
  if (!is_finite(to_goal) || !std::isfinite(robot.heading_rad) || std::isnan(max_steer_rad)) {
    out.input_valid = false;
    return out;
  }
  const double limit = std::max(max_steer_rad, 0.0);
  out.distance_m = to_goal.norm();
  out.at_goal = out.distance_m == 0.0;
  if (out.at_goal) {
    // No direction to prefer: an all-zero vote, so the behavior still counts as voting.
    out.goal_direction_rad = robot.heading_rad;
    out.vote = GaussianVote{0.0, 0.0, c.sigma_rad, c.weight};
    return out;
  }
  out.goal_direction_rad = direction_of(to_goal);
  out.steer_rad = std::clamp(wrap_angle(out.goal_direction_rad - robot.heading_rad), -limit, limit);
  out.vote = GaussianVote{out.steer_rad, 1.0, c.sigma_rad, c.weight};
  return out;
}

SteerToGoalResult steer_to_goal(const SteerToGoalConfig& c, const Pose2& robot, const Vec2& goal_m,
                                TurnArbiter& arbiter) {
  const SteerToGoalResult out = steer_to_goal(c, robot, goal_m, arbiter.arcs().max_steer_rad());
  if (out.input_valid) arbiter.vote(out.vote);
  return out;
}

}  // namespace cohort::runtime::ugv
