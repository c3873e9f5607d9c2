#include "cohort/console/progress_kind.hpp"

#include "cohort/lcmt_mission_progress.hpp"

namespace cohort::console {

std::string_view progress_kind_name(mlab::ProgressKind kind) {
  switch (kind) {
    case mlab::ProgressKind::step_started: return "step_started";
    case mlab::ProgressKind::step_done: return "step_done";
    case mlab::ProgressKind::step_failed: return "step_failed";
    case mlab::ProgressKind::robot_lost: return "robot_lost";
    case mlab::ProgressKind::robot_rejoined: return "robot_rejoined";
    case mlab::ProgressKind::mission_completed: return "mission_completed";
    case mlab::ProgressKind::mission_failed: return "mission_failed";
  }
  return "event";
}

std::optional<mlab::ProgressKind> progress_kind_of_message(std::int8_t event) {
  switch (event) {
    case lcmt_mission_progress::EVENT_STEP_STARTED: return mlab::ProgressKind::step_started;
    case lcmt_mission_progress::EVENT_STEP_DONE: return mlab::ProgressKind::step_done;
    case lcmt_mission_progress::EVENT_STEP_FAILED: return mlab::ProgressKind::step_failed;
    case lcmt_mission_progress::EVENT_ROBOT_LOST: return mlab::ProgressKind::robot_lost;
    case lcmt_mission_progress::EVENT_ROBOT_REJOINED: return mlab::ProgressKind::robot_rejoined;
    case lcmt_mission_progress::EVENT_MISSION_COMPLETED: return mlab::ProgressKind::mission_completed;
    case lcmt_mission_progress::EVENT_MISSION_FAILED: return mlab::ProgressKind::mission_failed;
    default: return std::nullopt;
  }
}

}  // namespace cohort::console
