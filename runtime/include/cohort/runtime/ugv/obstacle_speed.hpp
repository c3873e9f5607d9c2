#pragma once
/// obstacle-speed: the UGV behavior that slows the vehicle as the nearest obstacle
/// on the path it is driving gets closer.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/swept_path.hpp"

#include <cstddef>
#include <span>
#include <string>

namespace cohort::runtime::ugv {

class SpeedArbiter;

struct ObstacleSpeedConfig {
  VehicleGeometry vehicle;          ///< Wheelbase (path curvature) and half width (clearance).
  double margin_m = 0.5;            ///< Extra clearance beyond obstacle radius + half width, >= 0.
  double caution_distance_m = 10.0; ///< Full speed when the first contact is at or beyond it, > stop_distance_m.
  double stop_distance_m = 3.0;     ///< Speed 0 when the first contact is at or nearer, >= 0.
};

/// The vehicle's checks, margin_m >= 0, stop_distance_m >= 0, caution_distance_m >
/// stop_distance_m, all finite. Messages name "obstacle_speed.<param> = <value>".
bool validate(const ObstacleSpeedConfig& config, std::string* error);

struct ObstacleSpeedResult {
  double speed_vote_mps = 0.0;        ///< max_speed * zone_ramp(s, stop, caution).
  double contact_m = 0.0;             ///< First contact along the path; caution_distance_m when none.
  bool obstacle_ahead = false;        ///< A contact within the caution distance.
  bool input_valid = true;            ///< False for a non-finite pose or steer: the vote is 0 (stop).
  std::size_t ignored_obstacles = 0;  ///< Readings skipped for non-finite values.
};

/// The path ahead is the arc of front-wheel angle `steer_rad` (+ left), checked over
/// caution_distance_m with the same contact test as avoid_obstacles_steer (the held
/// clearance inside an obstacle's: a path that leads away is not slowed). Pass this
/// cycle's TurnDecision::steer_rad (decide the turn first): with the previous angle,
/// a vehicle turning away from an obstacle is slowed by the path it is leaving.
/// A non-finite heading or |steer_rad| >= pi/2 votes 0 (input_valid false). Pure.
ObstacleSpeedResult obstacle_speed(const ObstacleSpeedConfig& config, const Pose2& robot, double steer_rad,
                                   std::span<const ObstacleReading> obstacles, double max_speed_mps);

/// The same with the arbiter's max speed, and casts the vote as "obstacle_speed".
ObstacleSpeedResult obstacle_speed(const ObstacleSpeedConfig& config, const Pose2& robot, double steer_rad,
                                   std::span<const ObstacleReading> obstacles, SpeedArbiter& arbiter);

}  // namespace cohort::runtime::ugv
