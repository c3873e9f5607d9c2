#pragma once
/// What a controller knows at each step: its own state, what its sensors see,
/// the mission step and the operator's input. Filled by the simulator or a hardware
/// driver; fixed capacity, so refilling it never allocates.
///
/// Frames (see geometry.hpp): `pose` is in the world frame; every sensor offset is
/// robot-centred and world-aligned (the vector from the robot to the thing).

#include "cohort/runtime/bounded_list.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"
#include "cohort/runtime/mission_step.hpp"

#include <cstdint>

namespace cohort::runtime {

inline constexpr std::size_t kMaxObstacles = 128;
inline constexpr std::size_t kMaxTeammates = 64;
inline constexpr std::size_t kMaxObjects = 32;

/// A static obstacle: a circle.
struct ObstacleReading {
  Vec2 offset_m = Vec2::Zero();  ///< From the robot to the obstacle's centre.
  double radius_m = 0.0;
};

/// A teammate as last reported (possibly late: `age_s` says how late).
struct TeammateReading {
  std::int32_t id = -1;
  Vec2 offset_m = Vec2::Zero();  ///< From the robot to the teammate's centre.
  double heading_rad = 0.0;      ///< World frame.
  double speed_mps = 0.0;
  double age_s = 0.0;            ///< How old the report is.
};

/// A detectable object: a can, a basket, an attractor, a flag...
struct ObjectReading {
  std::int32_t id = -1;
  Label kind;                    ///< "can", "basket", "attractor", ...
  Label colour;                  ///< "red", ...
  Vec2 offset_m = Vec2::Zero();  ///< From the robot to the object's centre.
  double radius_m = 0.0;
};

/// The operator's joystick (report, section 3): a direction and how far the stick
/// is pushed, 0..1.
struct Teleautonomy {
  bool active = false;
  Vec2 vector = Vec2::Zero();  ///< World-aligned; length 0..1.
};

struct Perception {
  double time_s = 0.0;
  std::int32_t robot_id = 0;
  Pose2 pose;                    ///< World frame.
  double speed_mps = 0.0;
  double steer_rad = 0.0;        ///< Front-wheel angle (Ackermann), + left.
  BoundedList<ObstacleReading, kMaxObstacles> obstacles;
  BoundedList<TeammateReading, kMaxTeammates> teammates;
  BoundedList<ObjectReading, kMaxObjects> objects;
  std::int32_t holding_object_id = -1;  ///< -1: holding nothing.
  Label holding_kind;
  MissionStep mission;
  Teleautonomy teleop;
};

}  // namespace cohort::runtime
