#include "cohort/runtime/ugv/obstacle_speed.hpp"

#include "cohort/runtime/ugv/speed_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const ObstacleSpeedConfig& c, std::string* error) {
  if (!validate(c.vehicle, error, "obstacle_speed.vehicle")) return false;
  ConfigCheck check("obstacle_speed", error);
  check.non_negative("margin_m", c.margin_m);
  check.non_negative("stop_distance_m", c.stop_distance_m);
  check.greater("caution_distance_m", c.caution_distance_m, "stop_distance_m", c.stop_distance_m);
  return check.ok();
}

ObstacleSpeedResult obstacle_speed(const ObstacleSpeedConfig& c, const Pose2& robot, double steer_rad,
                                   std::span<const ObstacleReading> obstacles, double max_speed_mps) {
  ObstacleSpeedResult out;
  out.contact_m = c.caution_distance_m;
  // The path is unknown without a heading or with |steer| >= 90 degrees: stop.
  if (!std::isfinite(robot.heading_rad) || !(std::fabs(steer_rad) < kPi / 2.0)) {
    out.input_valid = false;
    out.ignored_obstacles = obstacles.size();
    return out;
  }
  const double max_speed = std::isfinite(max_speed_mps) ? std::max(max_speed_mps, 0.0) : 0.0;
  const double curvature = path_curvature_per_m(steer_rad, c.vehicle.wheelbase_m);
  const EgocentricFrame to_robot(robot.heading_rad);
  for (const ObstacleReading& ob : obstacles) {
    if (!is_finite(ob.offset_m) || !std::isfinite(ob.radius_m)) {
      ++out.ignored_obstacles;
      continue;
    }
    const Vec2 p = to_robot(ob.offset_m);
    const double clearance =
        held_clearance_m(p.norm(), std::max(ob.radius_m, 0.0) + c.vehicle.half_width_m, c.margin_m);
    const std::optional<double> s = first_contact_m(curvature, p, clearance, c.caution_distance_m);
    if (s && *s < out.contact_m) out.contact_m = *s;
  }
  out.obstacle_ahead = out.contact_m < c.caution_distance_m;
  out.speed_vote_mps = max_speed * zone_ramp(out.contact_m, c.stop_distance_m, c.caution_distance_m);
  return out;
}

ObstacleSpeedResult obstacle_speed(const ObstacleSpeedConfig& c, const Pose2& robot, double steer_rad,
                                   std::span<const ObstacleReading> obstacles, SpeedArbiter& arbiter) {
  const ObstacleSpeedResult out = obstacle_speed(c, robot, steer_rad, obstacles, arbiter.max_speed_mps());
  arbiter.vote("obstacle_speed", out.speed_vote_mps);
  return out;
}

}  // namespace cohort::runtime::ugv
