#pragma once
/// stop: the schema of a robot that holds still (CMDL STOP, an FSA's wait state).

#include "cohort/runtime/geometry.hpp"

namespace cohort::runtime {

/// Always the zero vector: under cooperative coordination a stop assemblage has no
/// other members, so the robot's commanded velocity is zero.
inline Vec2 stop() { return Vec2::Zero(); }

}  // namespace cohort::runtime
