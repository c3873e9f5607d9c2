#pragma once
/// `mlab replay`: draws a run again from its LCM log alone, and prints the progress
/// lines and the operator's actions it recorded (the actions marked on the trails). The log's COHORT/MLAB/RUN message names the overlay and holds
/// the world's obstacles; the robots' poses come from COHORT/SIM/STATE (runs in the
/// simulator) or from the robots' STATUS reports (runs with robots).

#include <ostream>
#include <string>

namespace cohort::mlab {

struct ReplayOptions {
  std::string picture_png, picture_svg;  ///< At least one (or operator_script).
  std::string overlay_path;              ///< "" to use the one the log names.
  /// Writes the operator's actions that were carried out as an operator script
  /// (`at T ACTION` lines, by time), to run them again with --operator; "" not.
  std::string operator_script;
};

struct ReplayResult {
  std::size_t events = 0;
  std::size_t states = 0;     ///< World states (or status reports) drawn from.
  std::size_t robots = 0;
  std::size_t operator_actions = 0;  ///< COHORT/MLAB/OPERATOR records (carried out or refused).
  bool completed = false;     ///< The log records the mission completed.
};

/// False (with a message naming the log, and the event number when the log is
/// damaged) when the log cannot be read or holds no run.
bool replay_log(const std::string& log_path, const ReplayOptions& options, std::ostream& out, ReplayResult* result,
                std::string* error);

}  // namespace cohort::mlab
