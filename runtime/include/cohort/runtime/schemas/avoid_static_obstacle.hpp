#pragma once
/// avoid-static-obstacle: the AuRA motor schema that repels a robot from obstacles.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"

#include <span>
#include <string>

namespace cohort::runtime {

/// The "infinite" magnitude MissionLab gives a repulsion inside the safety margin.
inline constexpr double kInfiniteRepulsion = 1.0e5;

struct AvoidStaticObstacleConfig {
  double sphere_m = 3.0;         ///< Width of the linear zone beyond the margin (avoid_obstacle_sphere).
  double safety_margin_m = 0.5;  ///< Added to each obstacle's radius (avoid_obstacle_safety_margin).
  /// TeamBots' cap: the sum is no longer than its strongest term, so a wall of many
  /// returns pushes no harder than one. Off in MissionLab.
  bool cap_at_strongest = false;
};

/// sphere_m > 0, safety_margin_m >= 0.
bool validate(const AvoidStaticObstacleConfig& config, std::string* error);

/// Magnitude for one obstacle at centre distance `d_m` with radius `r_m`: with
/// R = r + margin, kInfiniteRepulsion when d <= R, (sphere - (d - R)) / sphere when
/// R < d <= R + sphere, else 0.
double obstacle_repulsion(const AvoidStaticObstacleConfig& config, double d_m, double r_m);

/// Sum over `obstacles` of the repulsion away from each. An obstacle centred exactly
/// on the robot gives no direction and contributes nothing.
Vec2 avoid_static_obstacle(const AvoidStaticObstacleConfig& config, std::span<const ObstacleReading> obstacles);

}  // namespace cohort::runtime
