#pragma once
/// The faults of a run (`--fault`) as its log keeps them: lcmt_fault_event messages on
/// COHORT/MLAB/FAULT, from whoever carries them out (mlab, simserver).

#include "cohort/sim/server/fault_plan.hpp"
#include "cohort/sim/server/lcm_server.hpp"

#include "cohort/lcmt_fault_event.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::sim {

/// One event: `event` is one of lcmt_fault_event::EVENT_*; `robot_id` -1 for the team.
lcmt_fault_event fault_event(std::int8_t event, double mission_time_s, std::int32_t robot_id, std::uint64_t seed,
                             std::string text, std::int64_t utime);

/// The plan, one EVENT_PLANNED a fault (its text as describe_faults writes it), at
/// mission time 0.
std::vector<lcmt_fault_event> planned_fault_events(const FaultPlan& plan, std::uint64_t seed, std::int64_t utime);

/// What the server did to the traffic, in words: "412 perceptions and commands
/// dropped, 380 perceptions sent again, 0 commands missed".
std::string fault_tally(const LcmServerStats& stats);

}  // namespace cohort::sim
