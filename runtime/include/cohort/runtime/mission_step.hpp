#pragma once
/// The current mission step for a robot's unit, as the console sends it.

#include "cohort/mission/mission_command.hpp"
#include "cohort/runtime/bounded_list.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"

#include <cstdint>
#include <string_view>

namespace cohort::runtime {

/// CMDL's commands; what each one means is cohort/mission's table.
using mission::MissionCommand;
using mission::to_string;

/// The most members a unit may have in one mission step.
inline constexpr std::size_t kMaxUnitMembers = 64;

/// One step of a mission, for one unit.
struct MissionStep {
  std::int32_t step_index = -1;           ///< Running number of the step; -1 before any.
  Label step_label;                        ///< The script's own label ("2a").
  MissionCommand command = MissionCommand::none;
  bool has_goal = false;
  Vec2 goal_m = Vec2::Zero();              ///< World frame.
  double success_radius_m = 0.0;           ///< 0: the robot's own default.
  FormationShape formation = FormationShape::none;
  FormationReference reference = FormationReference::unit_center;
  Label technique;                         ///< CMDL TECHNIQUE, passed through.
  double speed_mps = 0.0;                  ///< CMDL SPEED; 0: the robot's own default.
  double timeout_s = 0.0;                  ///< OCCUPY ... UNTIL TIMEOUT; 0: none.
  BoundedList<std::int32_t, kMaxUnitMembers> unit_members;  ///< Robot ids in station order.
};

}  // namespace cohort::runtime
