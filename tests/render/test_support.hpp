#pragma once
// Hand-made robot bodies shared by the picture and record tests.

#include "cohort/render/world_state.hpp"

#include <cstdint>

namespace render_test {

using cohort::render::RobotBody;
using cohort::render::Vec2;

/// A robot body of radius 0.4 m at (x, y).
inline RobotBody body(std::int32_t id, double x, double y, double heading_rad = 0.0) {
  RobotBody b;
  b.id = id;
  b.pose.position_m = Vec2(x, y);
  b.pose.heading_rad = heading_rad;
  b.radius_m = 0.4;
  return b;
}

}  // namespace render_test
