#pragma once
/// A world as plain data: what the simulator's physics writes after each step, what
/// the console makes of the robots' reports, and what the sensors, the recorder and
/// the picture read. Positions are world frame, metres, in the overlay's coordinates.

#include "cohort/odl/scene.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"

#include <cstdint>
#include <vector>

namespace cohort::render {

using odl::CircleObstacle;
using odl::WallSegment;
using odl::WorldObject;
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
  std::int32_t fsa_state = -1;            ///< The FSA state of its last command; -1: none.
  Label fsa_state_name;                   ///< That state's name; "" when none.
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

/// The world of a static scene: its area, obstacles, walls and objects; no robots,
/// time 0.
WorldState world_of(odl::OverlayScene scene);

}  // namespace cohort::render
