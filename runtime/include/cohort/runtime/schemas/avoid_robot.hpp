#pragma once
/// avoid-robot: the AuRA motor schema that keeps teammates from colliding.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"

#include <span>
#include <string>

namespace cohort::runtime {

struct AvoidRobotConfig {
  double sphere_m = 30.0;     ///< No repulsion at or beyond this centre distance.
  double min_range_m = 15.0;  ///< "Infinite" repulsion at or inside it.
};

/// min_range_m >= 0, sphere_m > min_range_m.
bool validate(const AvoidRobotConfig& config, std::string* error);

/// Magnitude for one teammate at centre distance `d_m`: kInfiniteRepulsion when
/// d <= min_range, (sphere - d) / (sphere - min_range) when d < sphere, else 0.
double robot_repulsion(const AvoidRobotConfig& config, double d_m);

/// Sum over `teammates` of the repulsion away from each; a teammate at the robot's
/// own position gives no direction and contributes nothing.
Vec2 avoid_robot(const AvoidRobotConfig& config, std::span<const TeammateReading> teammates);

}  // namespace cohort::runtime
