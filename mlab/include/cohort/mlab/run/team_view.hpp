#pragma once
/// What the console knows of its robots at one moment: where each is and whether it
/// is still in the run. Filled from the simulator's world state, or from the robots'
/// own status reports when mlab commands real robots.

#include "cohort/runtime/geometry.hpp"

#include <cstdint>
#include <vector>

namespace cohort::mlab {

struct RobotView {
  std::int32_t id = -1;
  runtime::Vec2 position_m = runtime::Vec2::Zero();  ///< World frame.
  bool alive = true;                                 ///< False once lost or dead.
};

struct TeamView {
  double time_s = 0.0;              ///< Mission time (simulated time in the simulator).
  std::vector<RobotView> robots;    ///< Any order; robots absent count as not alive.
};

}  // namespace cohort::mlab
