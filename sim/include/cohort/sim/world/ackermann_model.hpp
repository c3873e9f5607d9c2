#pragma once
/// The Ackermann vehicle (the report's HUMMER, section 5.2): bicycle kinematics about
/// the rear axle, a front-wheel angle within +-32 degrees slewed at a steering rate and
/// left alone below 1 mph (the report's Steer class), and speed reached through a
/// throttle and a brake by a speed controller shaped like the report's Speed class.
/// Independent of the physics engine.

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/sim/world/vehicle_state.hpp"

#include <string>

namespace cohort::sim {

/// 1 mph in m/s (exact by definition of the mile).
inline constexpr double kOneMphMps = 0.44704;

struct AckermannConfig {
  /// Axle to axle: 3.30 m (130 in), the M998 HMMWV's published wheelbase.
  double wheelbase_m = 3.3;
  /// Front-wheel angle limit each side: 32 degrees (report, Steer class).
  double max_steer_rad = runtime::deg_to_rad(32.0);
  /// How fast the steering actuator moves the front wheels. Assumption.
  double steer_rate_rad_s = runtime::deg_to_rad(20.0);
  /// The wheels are not turned unless the vehicle is faster than this (report: 1 mph).
  double min_steer_speed_mps = kOneMphMps;
  /// Commanded speeds are clipped to this: 20 mph, an assumption for the robot Hummer.
  double max_speed_mps = 20.0 * kOneMphMps;
  /// Acceleration at full throttle (before drag). Assumption (~0-30 mph in 9 s).
  double throttle_accel_mps2 = 1.5;
  /// Deceleration at full brake. Assumption (~0.6 g).
  double brake_decel_mps2 = 6.0;
  /// Linear drag: deceleration drag_per_s * speed (rolling, air, engine braking). Assumption.
  double drag_per_s = 0.05;
  /// Throttle position change per second (the cruise-control servo). Assumption.
  double throttle_rate_per_s = 0.5;
  /// Brake position change per second ("slowly apply the brake"). Assumption.
  double brake_rate_per_s = 0.5;
  /// Throttle fraction added per m/s of speed shortfall, on top of the throttle that
  /// holds the wanted speed against drag.
  double speed_gain_per_mps = 0.2;
  /// With the throttle closed, the brake comes on only when faster than wanted by more
  /// than this; it is released once at or below the wanted speed.
  double brake_margin_mps = 0.5;
  /// Brake position for a stop (wanted speed 0): a safe, steady stop.
  double stop_brake = 0.5;
  /// A velocity command becomes a steer of velocity_steer_gain * heading error
  /// (clipped to max_steer_rad) and a speed of its length.
  double velocity_steer_gain = 1.0;
};

/// Each field finite; wheelbase, steer rate, throttle accel, brake decel, both rates,
/// max speed and velocity_steer_gain > 0; max_steer_rad in (0, pi/2); drag, speed
/// gain, margin and min steer speed >= 0; stop_brake in (0, 1]; and, with drag, a
/// max_speed_mps the throttle can reach (< throttle_accel_mps2 / drag_per_s).
/// Messages name "ackermann.<param> = <value>".
bool validate(const AckermannConfig& config, std::string* error);

class AckermannModel {
 public:
  /// Precondition: validate(config) holds (not checked here).
  explicit AckermannModel(const AckermannConfig& config = {}) : config_(config) {}

  const AckermannConfig& config() const { return config_; }

  /// One step of `dt_s` (> 0). Steer-speed mode: steer_rad (clipped to +-max_steer)
  /// and speed_mps (clipped to [0, max_speed]). Velocity mode: the steer toward the
  /// vector's direction (gain * heading error, clipped) and its length as the speed;
  /// a zero vector holds the steer and stops. The wheels slew toward the wanted angle
  /// at steer_rate only when the speed at the start of the step exceeds
  /// min_steer_speed_mps. The speed controller (see docs/simulator.md) sets throttle
  /// and brake; speed' = max(0, v + (throttle * a_T - drag * v - brake * a_B) dt),
  /// at most max_speed. The rear axle then moves along an arc of curvature
  /// tan(steer') / wheelbase: turn radius wheelbase / tan(steer). A command with a
  /// non-finite field it uses is taken as stop. Deterministic.
  VehicleState step(const VehicleState& state, const runtime::Command& command, double dt_s) const;

 private:
  AckermannConfig config_;
};

}  // namespace cohort::sim
