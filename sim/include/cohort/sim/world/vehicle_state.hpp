#pragma once
/// The state every vehicle model steps: pose, velocity and the actuators' positions.
/// Plain data; the models are pure functions of it, the command and the time step.

#include "cohort/runtime/geometry.hpp"

namespace cohort::sim {

/// What a vehicle model reads and writes each step. World frame, SI units.
struct VehicleState {
  runtime::Pose2 pose;                               ///< Centre (the rear axle for Ackermann) and heading.
  runtime::Vec2 velocity_mps = runtime::Vec2::Zero();  ///< Displacement over the last step / dt.
  double speed_mps = 0.0;        ///< Forward speed, >= 0 (|velocity| for holonomic).
  double turn_rate_rad_s = 0.0;  ///< Heading change over the last step / dt, + counter-clockwise.
  double steer_rad = 0.0;        ///< Front-wheel angle, + left (Ackermann only).
  double throttle = 0.0;         ///< Throttle position in [0, 1] (Ackermann only).
  double brake = 0.0;            ///< Brake position in [0, 1] (Ackermann only).
};

/// Moves `current` toward `target` by at most `max_step` (>= 0); lands exactly on
/// `target` when it is within reach, so limits are hit exactly, not approximately.
inline double approach(double current, double target, double max_step) {
  const double d = target - current;
  if (d <= max_step && d >= -max_step) return target;
  return d > 0.0 ? current + max_step : current - max_step;
}

}  // namespace cohort::sim
