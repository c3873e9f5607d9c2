#pragma once
// The part of the world a picture shows before its margin: the mission area, or the
// extent of everything drawn.

#include "cohort/runtime/geometry.hpp"
#include "cohort/render/run_record.hpp"

namespace cohort::render {

struct WorldBox {
  Vec2 min_m = Vec2::Zero();
  Vec2 max_m = Vec2::Zero();
};

/// The world's mission area when it has one; else the overlay's MISSION-AREA
/// (0,0 to width,height); else the box around every measure, obstacle, wall, object
/// and trail sample; else 0,0 to 10,10. A box of zero width or height is widened to a
/// tenth of the other side (1 m around a single point). Grown, when the run has marks,
/// to take in each of them with a twentieth of its longer side around it.
WorldBox picture_extent(const RunRecord& record);

}  // namespace cohort::render
