#pragma once
/// The teleautonomy tasks' metrics (the report's section 3.1: foraging, grazing and
/// herding), computed from a run's log alone, so a logged run can be scored again:
/// the steps each robot spent in each FSA state, the attractors delivered, the share
/// of the field grazed and the robots penned. Definitions: docs/teleautonomy-tasks.md.

#include "cohort/lcmt_sim_state.hpp"
#include "cohort/runtime/geometry.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cohort::mlab::experiment {

/// What the metrics read of a run's log: the world after every tick
/// (COHORT/SIM/STATE, in log order) and the mission area of the overlay the run
/// description (COHORT/MLAB/RUN) names.
struct TeleautoLog {
  std::vector<lcmt_sim_state> states;
  bool has_area = false;  ///< False when the overlay could not be read again.
  runtime::Vec2 area_min_m = runtime::Vec2::Zero();
  runtime::Vec2 area_max_m = runtime::Vec2::Zero();
};

/// Reads `log_path` (written by `mlab run --log`). False, with `error`, when it is
/// no LCM log, holds no run description, or a message in it is damaged.
bool read_teleauto_log(const std::string& log_path, TeleautoLog* log, std::string* error);

/// How the log is scored.
struct TeleautoScoring {
  double grazing_cell_m = 5.0;      ///< Side of the square cells the mission area is grazed in, m.
  std::string pen_colour = "pen";   ///< The colour of the container that is the pen.
};

/// One robot's steps (ticks) in each FSA state, by the state's name.
struct RobotStateSteps {
  std::int32_t robot_id = -1;
  std::map<std::string, std::int64_t> steps;  ///< Only ticks on which it had an FSA state.
  std::int64_t total = 0;                     ///< Their sum.
};

/// A run's teleautonomy metrics.
struct TeleautoMetrics {
  std::int64_t ticks = 0;                  ///< World states in the log: one per control step.
  std::vector<RobotStateSteps> robots;     ///< In the order of the first state's robots.
  int attractors = 0;                      ///< Objects of kind "attractor" in the last state.
  int delivered = 0;                       ///< Of those, in a container and carried by no one.
  /// The steps (world states, counted from 1) until the first one in which every
  /// attractor was delivered, and its simulated time; -1 when that never happened
  /// (or there are none).
  std::int64_t all_delivered_step = -1;
  double all_delivered_s = -1.0;
  int cells = 0;                           ///< Grazing cells in the mission area (0 without it).
  int cells_grazed = 0;                    ///< Cells a live robot's centre was in at some tick.
  double grazed_share = 0.0;               ///< cells_grazed / cells; 0 without cells.
  int penned = 0;  ///< Live robots whose centre is within the pen's radius in the last state.
};

/// Scores `log`. An empty log gives all zeros (and -1).
TeleautoMetrics teleauto_metrics(const TeleautoLog& log, const TeleautoScoring& scoring = {});

}  // namespace cohort::mlab::experiment
