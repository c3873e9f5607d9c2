#pragma once
/// The synchro-drive vehicle (the Nomad 150): all wheels steer together, so the robot
/// drives along its heading and turns that heading at a limited steering rate. Given
/// a velocity command it turns toward the commanded direction and drives at the
/// commanded speed times the cosine of the remaining heading error (never backward).
/// Independent of the physics engine.

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/sim/world/vehicle_state.hpp"

#include <string>

namespace cohort::sim {

struct SynchroConfig {
  /// Top translation speed. About 0.6 m/s for the Nomad 150 (the figure in the
  /// brief; not checked against a Nomadic manual).
  double max_speed_mps = 0.6;
  /// Translation acceleration limit. Assumption.
  double max_accel_mps2 = 0.5;
  /// Steering (heading) rate limit: about 45 deg/s for the Nomad 150 (the brief's figure).
  double max_turn_rate_rad_s = runtime::deg_to_rad(45.0);
  /// Steering acceleration limit. Assumption: full steering rate in half a second.
  double max_turn_accel_rad_s2 = runtime::deg_to_rad(90.0);
};

/// Every field finite and > 0. Messages name "synchro.<param> = <value>".
bool validate(const SynchroConfig& config, std::string* error);

class SynchroModel {
 public:
  /// Precondition: validate(config) holds (not checked here).
  explicit SynchroModel(const SynchroConfig& config = {}) : config_(config) {}

  const SynchroConfig& config() const { return config_; }

  /// One step of `dt_s` (> 0). The wanted direction and speed: velocity mode, the
  /// command vector's direction and length (a zero vector: hold the heading, speed
  /// 0); steer-speed mode, heading + steer_rad and speed_mps (< 0 taken as 0). The
  /// turn rate moves toward the largest rate that can still brake to a stop on the
  /// wanted direction in steps of max_turn_accel * dt_s (and <= max_turn_rate_rad_s,
  /// and no further than the error within this step), changing by at most
  /// max_turn_accel * dt_s; it may pass the direction by at most
  /// max_turn_accel * dt_s^2 / 8 where the braking steps do not come out even. Then
  /// the speed moves toward min(wanted, max_speed) * max(0, cos(remaining error)) by
  /// at most max_accel * dt_s, and the robot advances along its new heading. A
  /// command with a non-finite field it uses is taken as stop. Deterministic.
  VehicleState step(const VehicleState& state, const runtime::Command& command, double dt_s) const;

 private:
  SynchroConfig config_;
};

}  // namespace cohort::sim
