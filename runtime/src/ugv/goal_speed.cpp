#include "cohort/runtime/ugv/goal_speed.hpp"

#include "cohort/runtime/ugv/speed_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const GoalSpeedConfig& c, std::string* error) {
  ConfigCheck check("goal_speed", error);
  check.non_negative("cruise_speed_mps", c.cruise_speed_mps);
  check.positive("success_radius_m", c.success_radius_m);
  check.greater("slow_down_radius_m", c.slow_down_radius_m, "success_radius_m", c.success_radius_m);
  return check.ok();
}

GoalSpeedResult goal_speed(const GoalSpeedConfig& c, const Vec2& robot_m, const Vec2& goal_m, double max_speed_mps) {
  GoalSpeedResult out;
  const Vec2 to_goal = goal_m - robot_m;
  if (!is_finite(to_goal)) {
    out.input_valid = false;
    return out;
  }
  const double max_speed = std::isfinite(max_speed_mps) ? std::max(max_speed_mps, 0.0) : 0.0;
  out.distance_m = to_goal.norm();
  out.at_goal = out.distance_m <= c.success_radius_m;
  // Linear toward 0 at the goal itself, cut at the success radius: the vehicle
  // still moves (cruise * success / slow_down) when it reaches the radius.
  const double speed = out.at_goal ? 0.0 : c.cruise_speed_mps * zone_ramp(out.distance_m, 0.0, c.slow_down_radius_m);
  out.speed_vote_mps = std::clamp(speed, 0.0, max_speed);
  return out;
}

GoalSpeedResult goal_speed(const GoalSpeedConfig& c, const Vec2& robot_m, const Vec2& goal_m, SpeedArbiter& arbiter) {
  const GoalSpeedResult out = goal_speed(c, robot_m, goal_m, arbiter.max_speed_mps());
  arbiter.vote("goal_speed", out.speed_vote_mps);
  return out;
}

}  // namespace cohort::runtime::ugv
