#pragma once
/// The command line mlab gives a robot executable it starts: its id, seed, rate and
/// name, the LCM URL, NEW-ROBOT's parameters (`--param key=value`), its robot type and
/// the operator's personality file and the team key file.

#include "cohort/mlab/plan.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::mlab {

/// The arguments (after the executable's name) for `robot` of `plan`: seed `seed` + its
/// id, control rate `rate_hz`, `lcm_url`, `personality_path` and `team_key_path` unless
/// they are "".
std::vector<std::string> robot_arguments(const Plan& plan, const PlanRobot& robot, std::uint64_t seed, double rate_hz,
                                         const std::string& lcm_url, const std::string& personality_path,
                                         const std::string& team_key_path);

}  // namespace cohort::mlab
