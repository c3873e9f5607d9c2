#pragma once
/// The simulator's names for the world's plain data (cohort/render/world_state.hpp):
/// what the physics writes after each step and the sensors read.

#include "cohort/render/world_state.hpp"

namespace cohort::sim {

using render::CircleObstacle;
using render::Label;
using render::Pose2;
using render::RobotBody;
using render::Vec2;
using render::VehicleKind;
using render::WallSegment;
using render::WorldObject;
using render::WorldState;

}  // namespace cohort::sim
