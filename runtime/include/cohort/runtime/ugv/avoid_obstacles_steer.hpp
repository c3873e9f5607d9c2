#pragma once
/// avoid-obstacles-steer: the UGV behavior that votes against every steering arc
/// whose swept path runs into an obstacle, the sooner the harder.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/steering_arcs.hpp"
#include "cohort/runtime/ugv/swept_path.hpp"
#include "cohort/runtime/ugv/votes.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <string>

namespace cohort::runtime::ugv {

class TurnArbiter;

struct AvoidObstaclesSteerConfig {
  VehicleGeometry vehicle;   ///< Wheelbase (path curvature) and half width (clearance).
  double margin_m = 0.5;     ///< Extra clearance beyond obstacle radius + half width, >= 0.
  double lookahead_m = 15.0; ///< Path length checked per arc, > 0.
  /// The behavior's vote weight, >= 0. 2: twice a goal or formation vote, so a
  /// contact halfway along the lookahead (vote -0.5) outweighs a full vote for it.
  double weight = 2.0;
};

/// The vehicle's checks, margin_m >= 0, lookahead_m > 0, weight >= 0, all finite.
/// Messages name "avoid_obstacles_steer.<param> = <value>" (the vehicle's as
/// "avoid_obstacles_steer.vehicle.<param>").
bool validate(const AvoidObstaclesSteerConfig& config, std::string* error);

struct AvoidObstaclesSteerResult {
  ArcVotes votes;  ///< Per arc: -(1 - s / lookahead) for the first contact s, 0 when clear.
  std::array<double, kMaxArcs> contact_m{};  ///< Per arc: first contact s, lookahead_m when clear.
  std::size_t blocked_arcs = 0;       ///< Arcs with a contact within the lookahead.
  std::size_t ignored_obstacles = 0;  ///< Readings skipped for non-finite values.
};

/// For each arc k: the path of curvature tan(a_k) / wheelbase from the robot; for
/// each obstacle (offset rotated into the robot's frame by -heading), the first
/// arc length s at which the reference point comes within radius + half_width +
/// margin of its centre (first_contact_m), or of the held clearance once the robot
/// is inside that (held_clearance_m: then only the arcs that lead in are blocked);
/// the vote is -(1 - s / lookahead) for the nearest such s, 0 without one. An
/// obstacle right over the robot blocks every arc with -1. A negative radius counts
/// as 0. Pure.
AvoidObstaclesSteerResult avoid_obstacles_steer(const AvoidObstaclesSteerConfig& config, const Pose2& robot,
                                                std::span<const ObstacleReading> obstacles,
                                                const SteeringArcs& arcs);

/// The same over the arbiter's arcs, and casts the votes.
AvoidObstaclesSteerResult avoid_obstacles_steer(const AvoidObstaclesSteerConfig& config, const Pose2& robot,
                                                std::span<const ObstacleReading> obstacles, TurnArbiter& arbiter);

}  // namespace cohort::runtime::ugv
