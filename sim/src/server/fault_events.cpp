#include "cohort/sim/server/fault_events.hpp"

#include <sstream>

namespace cohort::sim {

lcmt_fault_event fault_event(std::int8_t event, double mission_time_s, std::int32_t robot_id, std::uint64_t seed,
                             std::string text, std::int64_t utime) {
  lcmt_fault_event m{};
  m.utime = utime;
  m.mission_time_s = mission_time_s;
  m.event = event;
  m.robot_id = robot_id;
  m.seed = static_cast<std::int64_t>(seed);
  m.text = std::move(text);
  return m;
}

std::vector<lcmt_fault_event> planned_fault_events(const FaultPlan& plan, std::uint64_t seed, std::int64_t utime) {
  std::vector<lcmt_fault_event> out;
  std::istringstream lines(describe_faults(plan));
  for (std::string line; std::getline(lines, line);)
    out.push_back(fault_event(lcmt_fault_event::EVENT_PLANNED, 0.0, -1, seed, line, utime));
  return out;
}

std::string fault_tally(const LcmServerStats& stats) {
  return std::to_string(stats.dropped_by_fault) + " perceptions and commands dropped, " +
         std::to_string(stats.perceptions_resent) + " perceptions sent again, " +
         std::to_string(stats.missed_commands) + " commands missed";
}

}  // namespace cohort::sim
