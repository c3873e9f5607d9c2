#include "cohort/runtime/ugv/maintain_formation_steer.hpp"

#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const FormationSteerConfig& c, std::string* error) {
  ConfigCheck check("maintain_formation_steer", error);
  check.non_negative("dead_zone_m", c.dead_zone_m);
  check.greater("controlled_zone_m", c.controlled_zone_m, "dead_zone_m", c.dead_zone_m);
  check.non_negative("stopped_speed_mps", c.stopped_speed_mps);
  check.non_negative("weight", c.weight);
  check.non_negative("sigma_rad", c.sigma_rad);
  return check.ok();
}

double formation_heading_correction_rad(const FormationSteerConfig& c, double lateral_m) {
  if (std::isnan(lateral_m)) return 0.0;
  const double magnitude = (kPi / 2.0) * zone_ramp(std::fabs(lateral_m), c.dead_zone_m, c.controlled_zone_m);
  // Left of the axis: + (the desired heading Fdir - correction is then to the right).
  return lateral_m >= 0.0 ? magnitude : -magnitude;
}

FormationSteerResult maintain_formation_steer(const FormationSteerConfig& c, const FormationSteerInput& in,
                                              double max_steer_rad) {
  FormationSteerResult out;
  out.vote.value = 0.0;
  out.vote.weight = 0.0;
  out.vote.sigma_rad = c.sigma_rad;
  const Vec2 from_station = in.robot.position_m - in.formation_position_m;
  if (!is_finite(from_station) || !std::isfinite(in.formation_heading_rad) || !std::isfinite(in.robot.heading_rad) ||
      std::isnan(in.formation_speed_mps) || std::isnan(max_steer_rad)) {
    out.input_valid = false;
    return out;
  }
  const double limit = std::max(max_steer_rad, 0.0);

  // Lateral offset from the axis line through Fpos along Fdir: + on its left.
  out.lateral_offset_m = cross(unit_vector(in.formation_heading_rad), from_station);
  out.heading_correction_rad = formation_heading_correction_rad(c, out.lateral_offset_m);
  out.formation_stopped = in.formation_speed_mps <= c.stopped_speed_mps;
  double desired = in.formation_heading_rad - out.heading_correction_rad;
  if (out.formation_stopped) {
    // Straight to the station; exactly on it there is no direction, so keep the heading.
    desired = (from_station.x() == 0.0 && from_station.y() == 0.0) ? in.robot.heading_rad
                                                                    : direction_of(-from_station);
  }
  out.desired_heading_rad = wrap_angle(desired);
  // From the unwrapped desired heading, so "keep the heading" is exactly 0.
  out.steer_rad = std::clamp(wrap_angle(desired - in.robot.heading_rad), -limit, limit);
  out.vote = GaussianVote{out.steer_rad, 1.0, c.sigma_rad, c.weight};
  return out;
}

FormationSteerResult maintain_formation_steer(const FormationSteerConfig& c, const FormationSteerInput& in,
                                              TurnArbiter& arbiter) {
  const FormationSteerResult out = maintain_formation_steer(c, in, arbiter.arcs().max_steer_rad());
  if (out.input_valid) arbiter.vote(out.vote);
  return out;
}

}  // namespace cohort::runtime::ugv
