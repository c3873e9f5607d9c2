#include "cohort/runtime/ugv/maintain_formation_speed.hpp"

#include "cohort/runtime/ugv/speed_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const FormationSpeedConfig& c, std::string* error) {
  ConfigCheck check("maintain_formation_speed", error);
  check.non_negative("dead_zone_m", c.dead_zone_m);
  check.greater("controlled_zone_m", c.controlled_zone_m, "dead_zone_m", c.dead_zone_m);
  check.non_negative("speed_gain_mps", c.speed_gain_mps);
  return check.ok();
}

double formation_delta_speed(const FormationSpeedConfig& c, double along_axis_m) {
  if (std::isnan(along_axis_m)) return 0.0;
  const double magnitude = zone_ramp(std::fabs(along_axis_m), c.dead_zone_m, c.controlled_zone_m);
  // Behind (Fpos ahead, along > 0): speed up; in front: slow down.
  return along_axis_m >= 0.0 ? magnitude : -magnitude;
}

FormationSpeedResult maintain_formation_speed(const FormationSpeedConfig& c, const FormationSpeedInput& in,
                                              double max_speed_mps) {
  FormationSpeedResult out;
  const double max_speed = std::isfinite(max_speed_mps) ? std::max(max_speed_mps, 0.0) : 0.0;
  const Vec2 to_station = in.formation_position_m - in.robot.position_m;
  const double base_mps =
      c.base == FormationSpeedBase::formation_speed ? in.formation_speed_mps : in.robot_speed_mps;
  if (!is_finite(to_station) || !std::isfinite(in.formation_heading_rad) || !std::isfinite(base_mps)) {
    out.input_valid = false;  // vote 0: the speed arbiter's minimum makes that a stop.
    return out;
  }
  out.along_axis_m = to_station.dot(unit_vector(in.formation_heading_rad));
  out.delta_speed = formation_delta_speed(c, out.along_axis_m);
  const double vote = base_mps + out.delta_speed * c.speed_gain_mps;
  out.speed_vote_mps = std::clamp(vote, 0.0, max_speed);
  return out;
}

FormationSpeedResult maintain_formation_speed(const FormationSpeedConfig& c, const FormationSpeedInput& in,
                                              SpeedArbiter& arbiter) {
  const FormationSpeedResult out = maintain_formation_speed(c, in, arbiter.max_speed_mps());
  arbiter.vote("maintain_formation_speed", out.speed_vote_mps);
  return out;
}

}  // namespace cohort::runtime::ugv
