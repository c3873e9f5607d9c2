#pragma once
/// A simulated run described on the simserver command line, until the console (mlab)
/// sends mission steps: a team placed at a point of the overlay, moving to another in
/// a formation, over an optional random obstacle field.

#include "cohort/odl/overlay.hpp"
#include "cohort/sim/server/simulation.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace cohort::sim {

struct ScenarioOptions {
  int robots = 4;
  VehicleKind vehicle = VehicleKind::holonomic;
  double robot_radius_m = 1.0;
  double max_speed_mps = 7.0;          ///< Holonomic top speed (Balch's max_velocity).
  double max_accel_mps2 = 10.0;
  std::string start = "";              ///< "PP-Charlie": the team's start point.
  Vec2 start_offset_m = Vec2::Zero();  ///< Added to the start point (CMDL START ... dx dy).
  double start_spacing_m = 25.0;       ///< Robots start abreast this far apart.
  std::string goal = "";               ///< "PP-Delta".
  runtime::FormationShape formation = runtime::FormationShape::wedge;
  runtime::FormationReference reference = runtime::FormationReference::unit_center;
  double success_radius_m = 0.0;       ///< 0: the robots' own.
  double speed_mps = 0.0;              ///< 0: the robots' own.
  double obstacle_coverage_percent = 0.0;  ///< > 0 adds a random field.
  double min_obstacle_radius_m = 3.0;
  double max_obstacle_radius_m = 15.0;
  std::uint64_t obstacle_seed = 5052;
  double keep_clear_m = 60.0;          ///< No random obstacle within this of start and goal.
  std::uint64_t seed = 1;              ///< Sensors' seed (controllers get seed + id).
  double control_rate_hz = 10.0;
  double physics_rate_hz = 20.0;
  double sensor_range_m = 60.0;
  double teammate_delay_s = 0.0;
  double teammate_drop_rate = 0.0;
  double formation_spacing_m = 50.0;   ///< For the formation error (the robots' own spacing).
  double arrival_radius_m = 0.0;       ///< 0: derived from the formation's size.
};

/// The simulation configuration for `options` over `overlay`; refuses (nullopt with a
/// message) unknown points and invalid numbers.
std::optional<SimulationConfig> make_scenario(const odl::Overlay& overlay, const ScenarioOptions& options,
                                              std::string* error);

}  // namespace cohort::sim
