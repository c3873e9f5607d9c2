#include "cohort/sim/world/synchro_model.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::sim {

using runtime::Vec2;

bool validate(const SynchroConfig& config, std::string* error) {
  runtime::ConfigCheck check("synchro", error);
  check.positive("max_speed_mps", config.max_speed_mps);
  check.positive("max_accel_mps2", config.max_accel_mps2);
  check.positive("max_turn_rate_rad_s", config.max_turn_rate_rad_s);
  check.positive("max_turn_accel_rad_s2", config.max_turn_accel_rad_s2);
  return check.ok();
}

VehicleState SynchroModel::step(const VehicleState& state, const runtime::Command& command, double dt_s) const {
  const double heading = state.pose.heading_rad;
  double wanted_heading = heading;
  double wanted_speed = 0.0;
  if (command.mode == runtime::CommandMode::velocity) {
    if (runtime::is_finite(command.velocity_mps)) {
      wanted_speed = command.velocity_mps.norm();
      if (wanted_speed > 0.0) wanted_heading = runtime::direction_of(command.velocity_mps);
    }
  } else if (std::isfinite(command.steer_rad) && std::isfinite(command.speed_mps)) {
    wanted_heading = heading + command.steer_rad;
    wanted_speed = std::max(0.0, command.speed_mps);
  }
  wanted_speed = std::min(wanted_speed, config_.max_speed_mps);

  // Turn: the fastest rate from which the heading can still stop on the wanted
  // direction, limited by the steering rate and by not passing it within this step.
  // Braking in steps of a = alpha * dt from n * a covers a * dt * n (n + 1) / 2, so
  // the rate that just stops in |error| is a * n with n solving that for |error|.
  const double error = runtime::wrap_angle(wanted_heading - heading);
  const double magnitude = std::abs(error);
  const double a = config_.max_turn_accel_rad_s2 * dt_s;
  const double n = (std::sqrt(1.0 + 8.0 * magnitude / (a * dt_s)) - 1.0) / 2.0;
  const double rate_magnitude = std::min({config_.max_turn_rate_rad_s, a * n, magnitude / dt_s});
  const double wanted_rate = error < 0.0 ? -rate_magnitude : rate_magnitude;
  const double rate = approach(state.turn_rate_rad_s, wanted_rate, a);
  const double new_heading = runtime::wrap_angle(heading + rate * dt_s);

  // Drive: the commanded speed times the cosine of what is left of the error.
  const double remaining = runtime::wrap_angle(wanted_heading - new_heading);
  const double target_speed = wanted_speed * std::max(0.0, std::cos(remaining));
  const double speed = approach(state.speed_mps, target_speed, config_.max_accel_mps2 * dt_s);

  VehicleState next = state;
  next.pose.heading_rad = new_heading;
  next.turn_rate_rad_s = rate;
  next.speed_mps = speed;
  next.velocity_mps = runtime::unit_vector(new_heading) * speed;
  next.pose.position_m = state.pose.position_m + next.velocity_mps * dt_s;
  next.steer_rad = 0.0;
  next.throttle = 0.0;
  next.brake = 0.0;
  return next;
}

}  // namespace cohort::sim
