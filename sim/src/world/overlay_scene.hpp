#pragma once
// Private: what of an ODL overlay the physics is made of (the area, static circles,
// walls with their openings cut, objects), checked and converted once, before the
// Box2D world is built.

#include "cohort/sim/odl/overlay.hpp"
#include "cohort/sim/world_state.hpp"

#include <string>
#include <vector>

namespace cohort::sim {

struct OverlayScene {
  Vec2 area_min_m = Vec2::Zero();
  Vec2 area_max_m = Vec2::Zero();
  std::vector<CircleObstacle> obstacles;  ///< OBSTACLE and OBJECT FIXED, in file order.
  std::vector<WallSegment> walls;         ///< After the openings are cut.
  std::vector<WorldObject> objects;       ///< Ids 0, 1, ... in file order.
};

/// Builds the scene (see World::create for what each statement becomes). False with
/// `error` set to "file:line:col: error: <KEYWORD> ..." for a measure that lacks what
/// it needs (too few points, a missing or non-positive radius or width, a coordinate
/// that is not finite) or a MISSION-AREA that is not positive.
bool build_overlay_scene(const odl::Overlay& overlay, double opening_snap_m, bool solid_boundaries, OverlayScene* scene,
                         std::string* error);

}  // namespace cohort::sim
