#pragma once
/// The holonomic vehicle (the lab robots, Denning MRV-2/MRV-3 in the original
/// demos): it moves in any direction at once, following a commanded velocity vector
/// within a speed limit and an acceleration limit. Independent of the physics engine.

#include "cohort/runtime/command.hpp"
#include "cohort/sim/world/vehicle_state.hpp"

#include <string>

namespace cohort::sim {

struct HolonomicConfig {
  /// Top speed. 1 m/s is an assumption (no published Denning figure was found).
  double max_speed_mps = 1.0;
  /// Largest change of the velocity vector per second (any direction). Assumption.
  double max_accel_mps2 = 1.0;
  /// The heading follows the direction of motion while faster than this; slower,
  /// it holds (a robot coming to rest keeps its last heading).
  double heading_min_speed_mps = 0.01;
};

/// max_speed_mps > 0, max_accel_mps2 > 0, heading_min_speed_mps >= 0, all finite.
/// Messages name "holonomic.<param> = <value>".
bool validate(const HolonomicConfig& config, std::string* error);

class HolonomicModel {
 public:
  /// Precondition: validate(config) holds (not checked here).
  explicit HolonomicModel(const HolonomicConfig& config = {}) : config_(config) {}

  const HolonomicConfig& config() const { return config_; }

  /// One step of `dt_s` (> 0). Velocity mode: the wanted velocity is the command's
  /// vector clipped to max_speed_mps. Steer-speed mode: speed_mps (< 0 taken as 0)
  /// in the direction heading + steer_rad. The velocity moves toward the wanted one
  /// by at most max_accel_mps2 * dt_s (reaching it exactly when within reach); the
  /// position advances by the new velocity * dt_s. A command with a non-finite field
  /// it uses is taken as stop. Deterministic; no allocation.
  VehicleState step(const VehicleState& state, const runtime::Command& command, double dt_s) const;

 private:
  HolonomicConfig config_;
};

}  // namespace cohort::sim
