#pragma once
/// One moment of a run as the console's pages are sent it, 10 to 20 times a second:
/// where the robots are, what they report of themselves, the mission's step, time and
/// pace, and what happened since the frame before.

#include "cohort/mlab/run/team_view.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cohort::console {

/// Something that happened between two frames: a progress line, an operator action.
struct FrameEvent {
  std::string kind;        ///< "step_started", "step_done", ..., "operator".
  double time_s = 0.0;     ///< Mission time.
  std::int32_t step = -1;  ///< The step it is about; -1 none.
  std::string text;        ///< The line mlab printed for it.
};

/// How the run is paced, for the page's clock and buttons.
struct Pace {
  double target_factor = 0.0;    ///< --realtime: mission seconds per wall second; 0 as fast as it goes.
  bool paced = false;            ///< The run can be paced (a lockstep simulation); false: it goes on its own.
  bool paused = false;
  double measured_factor = 0.0;  ///< Mission seconds per wall second over the last seconds.
};

struct ConsoleFrame {
  double time_s = 0.0;              ///< Mission time.
  double wall_s = 0.0;              ///< Wall time since the run started.
  Pace pace;
  std::int32_t current_step = -1;   ///< Index into the scene's steps; -1 none (not started, or ended).
  std::size_t steps_done = 0;
  std::string status = "running";   ///< "waiting", "running", "completed", "failed", "stopped".
  std::vector<mlab::RobotView> robots;
  std::vector<mlab::RobotReport> reports;  ///< Those that changed since the frame before.
  std::vector<FrameEvent> events;          ///< Since the frame before.
};

/// The frame as the page takes it: {"type":"frame", ...} (docs/console.md).
/// Positions and headings are rounded to a thousandth (mm, mrad).
std::string frame_json(const ConsoleFrame& frame);

}  // namespace cohort::console
