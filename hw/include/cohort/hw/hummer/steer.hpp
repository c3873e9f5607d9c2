#pragma once
/// The Steer class (report, section 5.2.2): the steering actuator's LM629, whose
/// encoder gives the front wheels' angle. It sets them between -32 and +32 degrees
/// (negative is right) at a velocity and acceleration, and will not turn the wheel
/// below 1 mph, to keep the force on it low; so it holds a Speed, which knows the
/// ground speed.

#include "cohort/hw/hummer/controller.hpp"

namespace cohort::hw::hummer {

class Speed;

class Steer final : public Controller {
 public:
  Steer(RegisterBus& bus, const Speed& speed);
  /// Resets the chip and loads its gains and stall flag; the wheels' angle now is
  /// straight ahead (they are straight when the stack starts).
  bool initialize();
  /// Whether the vehicle goes fast enough to turn the wheel: 1 mph, over the Speed's
  /// half second and over its last cycle (a braking vehicle's half second lags).
  bool can_turn() const;
  /// Below 1 mph: a move of the wheels still running is stopped where they are (the
  /// belt would slip: the encoder would no longer say where the wheels point).
  /// Nothing to do when the last move is complete.
  bool hold();
  /// Moves the wheels to `angle_deg` (clamped to +-32) at `velocity_deg_s` (> 0) and
  /// `acceleration_deg_s2` (> 0). Refused (false, error()) below 1 mph.
  bool set_angle(double angle_deg, double velocity_deg_s = 20.0, double acceleration_deg_s2 = 80.0);
  /// The last angle set, degrees.
  double commanded_deg() const { return commanded_deg_; }
  /// The wheels' angle from the encoder, degrees.
  bool read_angle(double* angle_deg);

  static constexpr double kMinSpeedMph = 1.0;

 private:
  const Speed& speed_;
  std::int32_t zero_counts_ = 0;
  double commanded_deg_ = 0.0;
};

}  // namespace cohort::hw::hummer
