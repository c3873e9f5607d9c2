#pragma once
/// The simulated world a plan asks for: the overlay, the random obstacle field of its
/// SET lines, and one robot per plan robot at its START place: a holonomic one, or
/// for a NEW-ROBOT with robot_type = HUMMER (the original's word for the UGV Demo II
/// HMMWV) an Ackermann one.

#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/sim/server/simulation.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cohort::mlab {

struct WorldOptions {
  double control_rate_hz = 10.0;   ///< Unless SET CYCLE-DURATION gives the period.
  double physics_rate_hz = 20.0;   ///< Raised to the next whole multiple of the control rate.
  /// Body radius unless SET ROBOT-LENGTH gives the length: 1 m on a field overlay,
  /// 0.4 m on a room-sized one (a mission area under 50 m on its longer side).
  std::optional<double> robot_radius_m;
  double max_speed_mps = 7.0;      ///< Holonomic top speed; raised to a kind's max_velocity.
  double hummer_radius_m = 2.0;    ///< A HUMMER's body radius (half its 4.6 m length, about).
  double max_accel_mps2 = 10.0;
  std::uint64_t seed = 1;          ///< Sensors' seed.
  double sensor_range_m = 60.0;
  /// Sigma (m, per axis) of the noise on every sensed position: obstacles, objects,
  /// teammates reported or sensed (sim::SensorConfig::position_noise_m).
  double position_noise_m = 0.0;
  double teammate_delay_s = 0.0;
  double teammate_drop_rate = 0.0;
  /// BOUNDARY lines as walls; MissionLab drew them only (see sim::WorldConfig).
  bool solid_boundaries = false;
};

/// The simulation configuration; refuses (nullopt, with a message) what cannot be
/// simulated (a robot with no place, an invalid rate).
std::optional<sim::SimulationConfig> make_world_config(const Plan& plan,
                                                       const std::vector<MissionExecutor::StartPose>& starts,
                                                       const RobotDefaults& defaults, const WorldOptions& options,
                                                       std::string* error);

}  // namespace cohort::mlab
