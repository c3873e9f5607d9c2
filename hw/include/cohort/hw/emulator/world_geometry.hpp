#pragma once
/// What an emulated sensor sees of an overlay's scene: rays cast against its walls,
/// circle obstacles and objects, and against moving circles (the other emulated
/// robots). Plain geometry on odl's scene; no physics engine.

#include "cohort/odl/scene.hpp"
#include "cohort/runtime/geometry.hpp"

#include <cstdint>
#include <limits>
#include <span>

namespace cohort::hw::emulator {

using runtime::Vec2;

/// A moving circle: another robot's body.
struct MovingCircle {
  std::int32_t id = -1;
  Vec2 centre_m = Vec2::Zero();
  double radius_m = 0.0;
};

/// What the scene holds for a sensor: the static scene and the robots, less one (the
/// sensing robot itself, `self_id`).
struct SceneView {
  const odl::OverlayScene* scene = nullptr;
  std::span<const MovingCircle> robots;
  std::int32_t self_id = -1;
};

/// The distance from `origin` along the unit direction at `direction_rad` to the first
/// surface the ray meets (a wall, a circle obstacle, an object that is not inside a
/// container or carried, a robot other than self), if within `max_range_m`; else
/// +infinity. A ray that starts inside a circle meets it at 0.
double ray_distance(const SceneView& view, const Vec2& origin, double direction_rad, double max_range_m);

/// Whether the disc at `centre_m` of `radius_m` overlaps a surface of the view.
bool overlaps(const SceneView& view, const Vec2& centre_m, double radius_m);

}  // namespace cohort::hw::emulator
