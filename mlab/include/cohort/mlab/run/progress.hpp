#pragma once
/// What happens as a mission runs, for the progress lines, the summary and the log.

#include <cstdint>
#include <string>

namespace cohort::mlab {

enum class ProgressKind : std::uint8_t {
  step_started,       ///< A step's commands were sent.
  step_done,          ///< Every command of the step is done.
  step_failed,        ///< The step ran out of time, or a unit of it has no robot left.
  robot_lost,         ///< A robot left the run (its process died, it stopped answering).
  robot_rejoined,     ///< A robot that left the run is heard from again and takes its place.
  mission_completed,  ///< QUIT, or the last step done.
  mission_failed,     ///< A step failed; the mission stops there.
};

struct ProgressEvent {
  ProgressKind kind = ProgressKind::step_started;
  double time_s = 0.0;          ///< Mission time.
  std::int32_t step_index = -1; ///< Index into Plan::steps; -1 when not about a step.
  std::string step_label;
  int robots_arrived = 0;       ///< At their unit's goal, of those in the step.
  int robots_in_step = 0;
  std::string text;             ///< What happened, in words ("scouts MOVETO PP-DELTA (column)").
};

}  // namespace cohort::mlab
