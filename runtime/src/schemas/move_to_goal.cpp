#include "cohort/runtime/schemas/move_to_goal.hpp"

#include "cohort/runtime/config_check.hpp"

namespace cohort::runtime {

bool validate(const MoveToGoalConfig& c, std::string* error) {
  ConfigCheck check("move_to_goal", error);
  check.non_negative("success_radius_m", c.success_radius_m);
  if (c.profile == GoalProfile::linear)
    check.greater("controlled_zone_m", c.controlled_zone_m, "success_radius_m", c.success_radius_m);
  return check.ok();
}

Vec2 move_to_goal(const MoveToGoalConfig& c, const Vec2& goal_offset_m) {
  if (!is_finite(goal_offset_m)) return Vec2::Zero();
  const double d = goal_offset_m.norm();
  if (d <= c.success_radius_m || d == 0.0) return Vec2::Zero();
  const Vec2 direction = goal_offset_m / d;
  if (c.profile == GoalProfile::unit) return direction;
  return direction * zone_ramp(d, c.success_radius_m, c.controlled_zone_m);
}

}  // namespace cohort::runtime
