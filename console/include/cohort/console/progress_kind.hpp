#pragma once
/// The names the page knows progress events by ("step_started", ...), from mlab's
/// own events and from the COHORT/MLAB/PROGRESS messages `mlab watch` hears.

#include "cohort/mlab/run/progress.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

namespace cohort::console {

/// "step_started", "step_done", "step_failed", "robot_lost", "robot_rejoined", "mission_completed", "mission_failed".
std::string_view progress_kind_name(mlab::ProgressKind kind);

/// The kind of an lcmt_mission_progress EVENT_* value; none for another value.
std::optional<mlab::ProgressKind> progress_kind_of_message(std::int8_t event);

}  // namespace cohort::console
