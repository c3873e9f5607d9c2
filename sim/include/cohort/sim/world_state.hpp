#pragma once
/// The simulated world as plain data: what the physics writes after each step and
/// what the sensors, the recorder and the picture read. Positions are world frame,
/// metres, in the overlay's coordinates.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"

#include <cstdint>
#include <vector>

namespace cohort::sim {

using runtime::Label;
using runtime::Pose2;
using runtime::Vec2;

/// Which vehicle model moves a robot.
enum class VehicleKind : std::uint8_t {
  holonomic,  ///< Velocity vector with speed and acceleration limits (the lab robots, MRV-3).
  synchro,    ///< Synchro drive: translation speed and steering rate (Nomad 150).
  ackermann,  ///< Car-like: wheelbase, front-wheel angle, throttle and brake (the Hummer).
};

/// A robot's body as the world last left it.
struct RobotBody {
  std::int32_t id = -1;
  VehicleKind vehicle = VehicleKind::holonomic;
  Pose2 pose;                       ///< Centre and heading.
  Vec2 velocity_mps = Vec2::Zero();
  double speed_mps = 0.0;           ///< Signed forward speed (|velocity| for holonomic).
  double steer_rad = 0.0;           ///< Front-wheel angle (Ackermann), + left.
  double radius_m = 0.5;
  bool alive = true;                ///< False once the robot died or was lost.
  std::int32_t holding_object_id = -1;
  std::uint64_t obstacle_collisions = 0;  ///< Contacts begun with obstacles and walls.
  std::uint64_t robot_collisions = 0;     ///< Contacts begun with other robots.
};

/// A static circular obstacle (ODL OBSTACLE, the random field, OBJECT ... FIXED).
struct CircleObstacle {
  Vec2 centre_m = Vec2::Zero();
  double radius_m = 0.0;
};

/// A static straight wall (ODL WALL, ROOM and HALLWAY sides, BOUNDARY when walled).
struct WallSegment {
  Vec2 a_m = Vec2::Zero();
  Vec2 b_m = Vec2::Zero();
};

/// Something robots can detect and, when movable, pick up, carry and drop.
struct WorldObject {
  std::int32_t id = -1;
  Label kind;                 ///< "can", "basket", "attractor", "flag", "object", ...
  Label colour;
  Vec2 position_m = Vec2::Zero();
  double radius_m = 0.0;
  bool movable = false;       ///< Can be picked up.
  bool container = false;     ///< Takes dropped objects (a basket).
  std::int32_t carried_by = -1;   ///< Robot id, or -1.
  std::int32_t inside = -1;       ///< Container object id once dropped in one, or -1.
};

/// The whole state, rewritten by the world after every physics step.
struct WorldState {
  double time_s = 0.0;
  std::uint64_t tick = 0;
  std::vector<RobotBody> robots;          ///< In the order they were added.
  std::vector<CircleObstacle> obstacles;
  std::vector<WallSegment> walls;
  std::vector<WorldObject> objects;
  Vec2 area_min_m = Vec2::Zero();         ///< The mission area's corners.
  Vec2 area_max_m = Vec2::Zero();
};

}  // namespace cohort::sim
