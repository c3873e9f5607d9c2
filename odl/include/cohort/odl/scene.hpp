#pragma once
/// What of an ODL overlay a world is made of: the mission area, static circles, walls
/// with their openings cut, and the objects, checked and converted once. The
/// simulator builds its Box2D world from it; pictures and the console draw it as it
/// is, with no physics.

#include "cohort/odl/overlay.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::odl {

using runtime::Label;
using runtime::Vec2;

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

/// The static scene of an overlay.
struct OverlayScene {
  Vec2 area_min_m = Vec2::Zero();
  Vec2 area_max_m = Vec2::Zero();
  std::vector<CircleObstacle> obstacles;  ///< OBSTACLE and OBJECT FIXED, in file order.
  std::vector<WallSegment> walls;         ///< After the openings are cut.
  std::vector<WorldObject> objects;       ///< Ids 0, 1, ... in file order.
};

/// How a scene is made of an overlay.
struct SceneOptions {
  /// An opening (GAP, DOOR) whose points lie within this of a wall's line is cut
  /// into that wall, m.
  double opening_snap_m = 0.1;
  /// BOUNDARY lines become walls (MissionLab only drew them; mlab's runs say false).
  bool solid_boundaries = true;
};

/// Builds the scene (see sim::World::create for what each statement becomes). False
/// with `error` set to "file:line:col: error: <KEYWORD> ..." for a measure that lacks
/// what it needs (too few points, a missing or non-positive radius or width, a
/// coordinate that is not finite) or a MISSION-AREA that is not positive.
bool build_overlay_scene(const Overlay& overlay, const SceneOptions& options, OverlayScene* scene, std::string* error);

}  // namespace cohort::odl
