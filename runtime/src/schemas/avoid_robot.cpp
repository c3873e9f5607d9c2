#include "cohort/runtime/schemas/avoid_robot.hpp"

#include "cohort/runtime/schemas/avoid_static_obstacle.hpp"
#include "cohort/runtime/config_check.hpp"

namespace cohort::runtime {

bool validate(const AvoidRobotConfig& c, std::string* error) {
  ConfigCheck check("avoid_robot", error);
  check.non_negative("min_range_m", c.min_range_m);
  check.greater("sphere_m", c.sphere_m, "min_range_m", c.min_range_m);
  return check.ok();
}

double robot_repulsion(const AvoidRobotConfig& c, double d_m) {
  if (d_m <= c.min_range_m) return kInfiniteRepulsion;
  if (d_m < c.sphere_m) return (c.sphere_m - d_m) / (c.sphere_m - c.min_range_m);
  return 0.0;
}

Vec2 avoid_robot(const AvoidRobotConfig& c, std::span<const TeammateReading> teammates) {
  Vec2 sum = Vec2::Zero();
  for (const auto& t : teammates) {
    if (!is_finite(t.offset_m)) continue;
    const double d = t.offset_m.norm();
    if (d == 0.0) continue;
    const double magnitude = robot_repulsion(c, d);
    if (magnitude != 0.0) sum -= t.offset_m * (magnitude / d);
  }
  return sum;
}

}  // namespace cohort::runtime
