#include "cohort/runtime/schemas/avoid_static_obstacle.hpp"

#include "cohort/runtime/config_check.hpp"

namespace cohort::runtime {

bool validate(const AvoidStaticObstacleConfig& c, std::string* error) {
  ConfigCheck check("avoid_static_obstacle", error);
  check.positive("sphere_m", c.sphere_m);
  check.non_negative("safety_margin_m", c.safety_margin_m);
  return check.ok();
}

double obstacle_repulsion(const AvoidStaticObstacleConfig& c, double d_m, double r_m) {
  const double inner = r_m + c.safety_margin_m;
  if (d_m <= inner) return kInfiniteRepulsion;
  if (d_m <= inner + c.sphere_m) return (c.sphere_m - (d_m - inner)) / c.sphere_m;
  return 0.0;
}

Vec2 avoid_static_obstacle(const AvoidStaticObstacleConfig& c, std::span<const ObstacleReading> obstacles) {
  Vec2 sum = Vec2::Zero();
  double strongest = 0.0;
  for (const auto& o : obstacles) {
    if (!is_finite(o.offset_m) || !std::isfinite(o.radius_m)) continue;
    const double d = o.offset_m.norm();
    if (d == 0.0) continue;
    const double magnitude = obstacle_repulsion(c, d, o.radius_m);
    if (magnitude == 0.0) continue;
    sum -= o.offset_m * (magnitude / d);
    strongest = std::max(strongest, magnitude);
  }
  return c.cap_at_strongest ? clip_length(sum, strongest) : sum;
}

}  // namespace cohort::runtime
