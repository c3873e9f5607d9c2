#pragma once
// Private: wall geometry for the scene. Polylines and polygons to segments, the two
// sides of a hallway, and openings (GAP, DOOR) cut out of walls.

#include "cohort/odl/scene.hpp"

#include <span>
#include <vector>

namespace cohort::odl {

/// Wall pieces shorter than this are dropped (Box2D wants edges of some length).
inline constexpr double kMinWallLength_m = 1e-3;

/// An opening to cut: the segment a..b and the opening's width along the wall.
struct Opening {
  Vec2 a_m = Vec2::Zero();
  Vec2 b_m = Vec2::Zero();
  double width_m = 0.0;
};

/// Appends the segments between consecutive points (and last to first when `closed`
/// and the polygon is not already closed); zero-length pieces are skipped.
void append_polyline(std::span<const Vec2> points, bool closed, std::vector<WallSegment>* out);

/// Appends the two sides of a hallway: the centre line offset by +-width_m / 2, with
/// mitred joints (a mitre is capped at 4 half-widths). Ends are left open. Needs two
/// distinct points; returns false otherwise.
bool append_hallway_sides(std::span<const Vec2> centre, double width_m, std::vector<WallSegment>* out);

/// `walls` with every opening cut out. For each wall segment and opening: when both
/// of the opening's points lie within `snap_m` of the wall's line, the cut is centred
/// on the midpoint of their projections onto it, as wide as width_m; otherwise, when
/// the opening's segment crosses the wall segment (ends included), the cut is centred
/// on the crossing point, width_m wide along the wall. Pieces shorter than
/// kMinWallLength_m are dropped. The order of walls is kept.
std::vector<WallSegment> cut_openings(std::span<const WallSegment> walls, std::span<const Opening> openings,
                                      double snap_m);

}  // namespace cohort::odl
