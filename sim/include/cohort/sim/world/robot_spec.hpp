#pragma once
/// What the world needs to add a robot: its id, vehicle model and configuration,
/// start pose and body radius.

#include "cohort/runtime/geometry.hpp"
#include "cohort/sim/world/ackermann_model.hpp"
#include "cohort/sim/world/holonomic_model.hpp"
#include "cohort/sim/world/synchro_model.hpp"
#include "cohort/sim/world_state.hpp"

#include <cstdint>

namespace cohort::sim {

struct RobotSpec {
  std::int32_t id = -1;                          ///< >= 0, unique in the world.
  VehicleKind vehicle = VehicleKind::holonomic;  ///< Picks which of the three configs is used.
  HolonomicConfig holonomic;
  SynchroConfig synchro;
  AckermannConfig ackermann;
  Pose2 start;                                   ///< World frame; must not overlap anything solid.
  double radius_m = 0.5;                         ///< The body is a circle of this radius.
};

}  // namespace cohort::sim
