#include "cohort/sim/world/ackermann_model.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::sim {

bool validate(const AckermannConfig& config, std::string* error) {
  runtime::ConfigCheck check("ackermann", error);
  check.positive("wheelbase_m", config.wheelbase_m);
  check.in_open("max_steer_rad", config.max_steer_rad, 0.0, runtime::kPi / 2.0);
  check.positive("steer_rate_rad_s", config.steer_rate_rad_s);
  check.non_negative("min_steer_speed_mps", config.min_steer_speed_mps);
  check.positive("max_speed_mps", config.max_speed_mps);
  check.positive("throttle_accel_mps2", config.throttle_accel_mps2);
  check.positive("brake_decel_mps2", config.brake_decel_mps2);
  check.non_negative("drag_per_s", config.drag_per_s);
  check.positive("throttle_rate_per_s", config.throttle_rate_per_s);
  check.positive("brake_rate_per_s", config.brake_rate_per_s);
  check.non_negative("speed_gain_per_mps", config.speed_gain_per_mps);
  check.non_negative("brake_margin_mps", config.brake_margin_mps);
  check.in_open_closed("stop_brake", config.stop_brake, 0.0, 1.0);
  check.positive("velocity_steer_gain", config.velocity_steer_gain);
  if (check.ok() && config.drag_per_s > 0.0) {
    const double terminal_mps = config.throttle_accel_mps2 / config.drag_per_s;
    if (!(config.max_speed_mps < terminal_mps))
      check.fail("max_speed_mps", config.max_speed_mps,
                 "must be below throttle_accel_mps2 / drag_per_s (" + runtime::ConfigCheck::number(terminal_mps) +
                     "), the top speed at full throttle");
  }
  return check.ok();
}

VehicleState AckermannModel::step(const VehicleState& state, const runtime::Command& command, double dt_s) const {
  const AckermannConfig& c = config_;
  const double heading = state.pose.heading_rad;

  // What the command asks for: a front-wheel angle and a speed.
  double wanted_steer = state.steer_rad;
  double wanted_speed = 0.0;
  if (command.mode == runtime::CommandMode::steer_speed) {
    if (std::isfinite(command.steer_rad) && std::isfinite(command.speed_mps)) {
      wanted_steer = command.steer_rad;
      wanted_speed = std::max(0.0, command.speed_mps);
    }
  } else if (runtime::is_finite(command.velocity_mps)) {
    wanted_speed = command.velocity_mps.norm();
    if (wanted_speed > 0.0) {
      const double error = runtime::wrap_angle(runtime::direction_of(command.velocity_mps) - heading);
      wanted_steer = c.velocity_steer_gain * error;
    }
  }
  wanted_steer = std::clamp(wanted_steer, -c.max_steer_rad, c.max_steer_rad);
  wanted_speed = std::min(wanted_speed, c.max_speed_mps);

  // Steer class: the wheel is turned only above the minimum speed.
  double steer = state.steer_rad;
  if (state.speed_mps > c.min_steer_speed_mps) steer = approach(steer, wanted_steer, c.steer_rate_rad_s * dt_s);
  steer = std::clamp(steer, -c.max_steer_rad, c.max_steer_rad);

  // Speed class: throttle when slower, ease off when faster, then brake; brake to a
  // steady stop on a wanted speed of zero.
  const double v = state.speed_mps;
  double throttle = state.throttle;
  double brake = state.brake;
  if (wanted_speed <= 0.0) {
    throttle = 0.0;
    brake = approach(brake, c.stop_brake, c.brake_rate_per_s * dt_s);
  } else {
    const double hold = c.drag_per_s * wanted_speed / c.throttle_accel_mps2;
    const double throttle_target = std::clamp(hold + c.speed_gain_per_mps * (wanted_speed - v), 0.0, 1.0);
    throttle = approach(throttle, throttle_target, c.throttle_rate_per_s * dt_s);
    if (v <= wanted_speed) {
      brake = 0.0;
    } else if (v > wanted_speed + c.brake_margin_mps && throttle == 0.0) {
      brake = approach(brake, 1.0, c.brake_rate_per_s * dt_s);
    }
  }
  const double accel = throttle * c.throttle_accel_mps2 - c.drag_per_s * v - brake * c.brake_decel_mps2;
  const double speed = std::clamp(v + accel * dt_s, 0.0, c.max_speed_mps);

  // Bicycle kinematics about the rear axle, integrated along the exact arc so that a
  // steady steer traces a circle of radius wheelbase / tan(steer).
  const double turn = speed * std::tan(steer) / c.wheelbase_m * dt_s;
  const double chord_factor = turn == 0.0 ? 1.0 : std::sin(turn / 2.0) / (turn / 2.0);
  const runtime::Vec2 displacement = runtime::unit_vector(heading + turn / 2.0) * (speed * dt_s * chord_factor);

  VehicleState next = state;
  next.pose.position_m = state.pose.position_m + displacement;
  next.pose.heading_rad = runtime::wrap_angle(heading + turn);
  next.velocity_mps = displacement / dt_s;
  next.speed_mps = speed;
  next.turn_rate_rad_s = turn / dt_s;
  next.steer_rad = steer;
  next.throttle = throttle;
  next.brake = brake;
  return next;
}

}  // namespace cohort::sim
