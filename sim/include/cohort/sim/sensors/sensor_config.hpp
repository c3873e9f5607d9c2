#pragma once
/// What each simulated robot's sensors can see: ranges, noise, and the delay and loss
/// of teammates' position reports; and the set-up of the sensors for a whole world.

#include "cohort/runtime/teammate_source.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace cohort::sim {

/// One robot's sensors. Defaults: noise-free, instant, lossless reports; ranges suited
/// to the metre-scale MissionLab demos (30 m, the avoid-obstacle sphere of DESIGN.md).
struct SensorConfig {
  /// Circle obstacles whose edge (centre distance minus radius) is within this
  /// distance are seen, and walls whose nearest point is. Inclusive.
  double obstacle_range_m = 30.0;
  /// Teammates whose centre is within this distance are reported, whatever their unit.
  /// 0: no distance limit -- the whole team as over a radio when the robot has no unit,
  /// only its unit (at any distance) when it has one. See Sensors for the rules.
  double teammate_range_m = 0.0;
  /// Objects whose edge is within this distance are seen. Inclusive.
  double object_range_m = 30.0;
  /// Sigma of the Gaussian noise added to each axis of every sensed position: obstacle
  /// centres, wall points, teammates' reported positions, objects. 0: exact.
  double position_noise_m = 0.0;
  /// Sigma of the Gaussian noise added to each axis of the robot's own position. 0: exact.
  double localization_noise_m = 0.0;
  /// Sigma of the Gaussian noise added to the robot's own heading. 0: exact.
  double localization_heading_noise_rad = 0.0;
  /// Latency of teammates' position reports: a report of where a teammate was at time
  /// t arrives at t + delay (the report's UGVs saw up to 7 s).
  double teammate_delay_s = 0.0;
  /// Probability, 0..1, that a teammate's report is lost on its way to this robot; the
  /// robot keeps the last report it got, growing older.
  double teammate_drop_rate = 0.0;
  /// A teammate report older than this is no longer given. Must be >= teammate_delay_s.
  double teammate_max_age_s = 10.0;
  /// Where this robot's teammates come from: their position reports (the model
  /// above), or its own sensors, which see every alive robot whose edge is within
  /// obstacle_range_m, where it is now (age 0), with position_noise_m, through
  /// obstacles (as obstacles are seen), heading and speed 0 (unknown).
  runtime::TeammateSource teammate_source = runtime::TeammateSource::reported;
  /// Seeds this robot's noise and losses (together with its id).
  std::uint64_t seed = 1;
};

/// Ranges > 0 (teammate_range_m >= 0), noise sigmas >= 0, delay >= 0, drop rate in
/// [0, 1], max age > 0 and >= the delay, all finite. Messages name the parameter and
/// its value: "sensor.teammate_drop_rate = 1.5: must be in [0, 1]".
bool validate(const SensorConfig& config, std::string* error);

/// One robot's entry in the world's sensor set-up.
struct RobotSensorSetup {
  std::int32_t robot_id = -1;  ///< The WorldState robot id (>= 0, unique).
  /// The robot's unit (the mission's grouping, e.g. a formation), -1 for none. Unit
  /// mates exchange position reports at any distance.
  std::int32_t unit_id = -1;
  SensorConfig sensor;
};

/// Settings for the whole set of sensors.
struct SensorsConfig {
  /// How often `Sensors::update` is called: the control rate. Sizes the history of
  /// teammates' positions that delayed reports are read from.
  double update_rate_hz = 10.0;
  /// Cell size of the spatial indices; 0 picks, for each index, the largest range of
  /// that kind over the robots: obstacle range for obstacles and walls, teammate range
  /// for robots (50 m when every teammate range is 0), object range for objects.
  double grid_cell_m = 0.0;
  /// Cap on each index's cell count (see SpatialGridConfig::max_cells).
  std::size_t max_grid_cells = std::size_t{1} << 20;
};

/// update_rate_hz > 0, grid_cell_m >= 0, max_grid_cells in [1, 2^31], then every
/// robot: robot_id >= 0 and unique, unit_id >= -1, and its SensorConfig. Messages as
/// "sensors.robots[2].robot_id = 7: must be unique (robots[0] has it too)" and
/// "sensors.robot[7].teammate_drop_rate = 1.5: must be in [0, 1]".
bool validate(const SensorsConfig& config, std::span<const RobotSensorSetup> robots, std::string* error);

}  // namespace cohort::sim
