#pragma once
/// maintain-formation: the AuRA motor schema that pulls a robot to its station,
/// with the report's three zones (Figure 4): dead, controlled, ballistic.

#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/geometry.hpp"

#include <string>

namespace cohort::runtime {

struct MaintainFormationConfig {
  double dead_zone_radius_m = 5.0;    ///< formation_dead_zone_radius: zero output within it.
  double saturation_length_m = 20.0;  ///< formation_saturation_length: width of the controlled zone.
};

/// dead_zone_radius_m >= 0; the controlled zone (dead zone + saturation length) must
/// be larger than the dead zone, i.e. saturation_length_m > 0.
bool validate(const MaintainFormationConfig& config, std::string* error);

/// Magnitude at distance `l_m` from the station: 0 for l <= dead zone,
/// (l - dead) / saturation in the controlled zone, 1 in the ballistic zone beyond.
double formation_magnitude(const MaintainFormationConfig& config, double l_m);

/// The vector from the robot at `robot_m` toward its station, of formation_magnitude;
/// zero when the robot keeps no station.
Vec2 maintain_formation(const MaintainFormationConfig& config, const FormationPosition& position,
                        const Vec2& robot_m);

}  // namespace cohort::runtime
