#include "cohort/runtime/schemas/maintain_formation.hpp"

#include "cohort/runtime/config_check.hpp"

namespace cohort::runtime {

bool validate(const MaintainFormationConfig& c, std::string* error) {
  ConfigCheck check("maintain_formation", error);
  check.non_negative("dead_zone_radius_m", c.dead_zone_radius_m);
  if (check.ok() && !(c.saturation_length_m > 0.0 && std::isfinite(c.saturation_length_m)))
    check.fail("saturation_length_m", c.saturation_length_m,
               "the controlled zone (dead zone + saturation length) must be larger than the dead zone");
  return check.ok();
}

double formation_magnitude(const MaintainFormationConfig& c, double l_m) {
  return zone_ramp(l_m, c.dead_zone_radius_m, c.dead_zone_radius_m + c.saturation_length_m);
}

Vec2 maintain_formation(const MaintainFormationConfig& c, const FormationPosition& position, const Vec2& robot_m) {
  if (!position.has_station) return Vec2::Zero();
  const Vec2 to_station = position.station_m - robot_m;
  if (!is_finite(to_station)) return Vec2::Zero();
  const double l = to_station.norm();
  const double magnitude = formation_magnitude(c, l);
  if (magnitude == 0.0) return Vec2::Zero();
  return to_station * (magnitude / l);
}

}  // namespace cohort::runtime
