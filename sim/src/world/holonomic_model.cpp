#include "cohort/sim/world/holonomic_model.hpp"

#include "cohort/runtime/config_check.hpp"

#include <cmath>

namespace cohort::sim {

using runtime::Vec2;

bool validate(const HolonomicConfig& config, std::string* error) {
  runtime::ConfigCheck check("holonomic", error);
  check.positive("max_speed_mps", config.max_speed_mps);
  check.positive("max_accel_mps2", config.max_accel_mps2);
  check.non_negative("heading_min_speed_mps", config.heading_min_speed_mps);
  return check.ok();
}

namespace {

// `v` no longer than `max_length`; divides before multiplying so that an
// axis-aligned vector lands exactly on the limit.
Vec2 clip_to(const Vec2& v, double max_length) {
  const double n = v.norm();
  if (n <= max_length) return v;
  return (v / n) * max_length;
}

}  // namespace

VehicleState HolonomicModel::step(const VehicleState& state, const runtime::Command& command, double dt_s) const {
  Vec2 wanted = Vec2::Zero();
  if (command.mode == runtime::CommandMode::velocity) {
    if (runtime::is_finite(command.velocity_mps)) wanted = command.velocity_mps;
  } else if (std::isfinite(command.steer_rad) && std::isfinite(command.speed_mps) && command.speed_mps > 0.0) {
    wanted = runtime::unit_vector(state.pose.heading_rad + command.steer_rad) * command.speed_mps;
  }
  wanted = clip_to(wanted, config_.max_speed_mps);

  const Vec2 change = wanted - state.velocity_mps;
  const double max_change = config_.max_accel_mps2 * dt_s;
  const double change_norm = change.norm();
  const Vec2 velocity = change_norm <= max_change
                            ? wanted
                            : clip_to(state.velocity_mps + change * (max_change / change_norm), config_.max_speed_mps);

  VehicleState next = state;
  next.velocity_mps = velocity;
  next.speed_mps = velocity.norm();
  next.pose.position_m = state.pose.position_m + velocity * dt_s;
  if (next.speed_mps > config_.heading_min_speed_mps) next.pose.heading_rad = runtime::direction_of(velocity);
  next.turn_rate_rad_s = runtime::wrap_angle(next.pose.heading_rad - state.pose.heading_rad) / dt_s;
  next.steer_rad = 0.0;
  next.throttle = 0.0;
  next.brake = 0.0;
  return next;
}

}  // namespace cohort::sim
