// The operator's personality and param actions: carried out on controllers in
// mlab's own process (all or nothing across the robots), or as the COHORT/PARAMS
// message robots out there apply themselves.

#pragma once

#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/runtime/controller.hpp"
#include "cohort/runtime/params/personality.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::mlab {

/// Carries out a personality or param action on `controllers` (a param with a
/// robot id: only on the controller at that index). All or nothing: when one
/// refuses, every controller is put back as it was, and `why` names the robot.
/// A personality action moves the trait on every controller that has it: in the
/// run's `personality` file (null: none), or else among its own declared traits.
bool change_parameters(const OperatorAction& action, const std::vector<runtime::Controller*>& controllers,
                       const runtime::Personality* personality, std::string* why);

/// The COHORT/PARAMS message for a personality or param action, to robot
/// `target_robot_id` (an LCM id; lcmt_parameter_change::ALL_ROBOTS for every robot).
lcmt_parameter_change parameter_message(const OperatorAction& action, std::int32_t target_robot_id,
                                        std::int64_t utime);

}  // namespace cohort::mlab
