#include "cohort/mlab/run/robot_arguments.hpp"

#include "cohort/support/format_number.hpp"

namespace cohort::mlab {

std::vector<std::string> robot_arguments(const Plan& plan, const PlanRobot& robot, std::uint64_t seed, double rate_hz,
                                         const std::string& lcm_url, const std::string& personality_path,
                                         const std::string& team_key_path) {
  std::vector<std::string> a{"--id", std::to_string(robot.id), "--seed",
                             std::to_string(seed + static_cast<std::uint64_t>(robot.id)),
                             "--rate", std::to_string(rate_hz), "--name", robot.name};
  if (!lcm_url.empty()) a.insert(a.end(), {"--lcm-url", lcm_url});
  const auto& kind = plan.kinds[robot.kind];
  for (const auto& [key, value] : kind.parameters)
    a.insert(a.end(), {"--param", key + "=" + support::exact_number(value)});
  for (const auto& [key, value] : kind.settings)
    if (key == "robot_type") a.insert(a.end(), {"--robot-type", value});
  if (!personality_path.empty()) a.insert(a.end(), {"--personality", personality_path});
  if (!team_key_path.empty()) a.insert(a.end(), {"--team-key", team_key_path});
  return a;
}

}  // namespace cohort::mlab
