#include "cohort/mlab/run/progress_line.hpp"

#include <cstdio>

namespace cohort::mlab {

std::string progress_line(const ProgressEvent& e, double wall_s) {
  const char* what = "";
  switch (e.kind) {
    case ProgressKind::step_started: what = "started"; break;
    case ProgressKind::step_done: what = "done"; break;
    case ProgressKind::step_failed: what = "FAILED"; break;
    case ProgressKind::robot_lost: what = "robot lost"; break;
    case ProgressKind::robot_rejoined: what = "robot rejoined"; break;
    case ProgressKind::mission_completed: what = "mission completed"; break;
    case ProgressKind::mission_failed: what = "mission FAILED"; break;
  }
  char head[160];
  if (e.step_index >= 0 && e.kind != ProgressKind::robot_lost && e.kind != ProgressKind::robot_rejoined)
    std::snprintf(head, sizeof head, "mlab: step %-4s %-8s t=%.1f s  wall %.2f s", e.step_label.c_str(), what, e.time_s,
                  wall_s);
  else
    std::snprintf(head, sizeof head, "mlab: %s  t=%.1f s  wall %.2f s", what, e.time_s, wall_s);
  std::string line = head;
  if (e.kind == ProgressKind::step_done || e.kind == ProgressKind::step_failed) {
    char counts[64];
    std::snprintf(counts, sizeof counts, "  %d/%d robots arrived", e.robots_arrived, e.robots_in_step);
    line += counts;
  }
  if (!e.text.empty()) line += "  " + e.text;
  return line;
}

lcmt_mission_progress progress_message(const ProgressEvent& e, const std::string& line, std::int64_t utime) {
  lcmt_mission_progress m{};
  m.utime = utime;
  m.mission_time_s = e.time_s;
  switch (e.kind) {
    case ProgressKind::step_started: m.event = lcmt_mission_progress::EVENT_STEP_STARTED; break;
    case ProgressKind::step_done: m.event = lcmt_mission_progress::EVENT_STEP_DONE; break;
    case ProgressKind::step_failed: m.event = lcmt_mission_progress::EVENT_STEP_FAILED; break;
    case ProgressKind::robot_lost: m.event = lcmt_mission_progress::EVENT_ROBOT_LOST; break;
    case ProgressKind::robot_rejoined: m.event = lcmt_mission_progress::EVENT_ROBOT_REJOINED; break;
    case ProgressKind::mission_completed: m.event = lcmt_mission_progress::EVENT_MISSION_COMPLETED; break;
    case ProgressKind::mission_failed: m.event = lcmt_mission_progress::EVENT_MISSION_FAILED; break;
  }
  m.step_index = e.step_index;
  m.step_label = e.step_label;
  m.robots_arrived = e.robots_arrived;
  m.robots_in_step = e.robots_in_step;
  m.text = line;
  return m;
}

}  // namespace cohort::mlab
