#pragma once
/// What a run's LCM log (mlab run --log) says about how it went, gathered in one
/// pass: each robot's path, its formation error against its station, its collisions,
/// and the mission's end. The metrics (metrics.hpp) are computed from it, so a logged
/// run can be scored again at any time (`mlab score`).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cohort::mlab {

/// One robot of a logged run.
struct RobotTrace {
  std::int32_t id = -1;
  std::string name;
  bool seen = false;                     ///< Some world state held it.
  double start_x_m = 0.0, start_y_m = 0.0;  ///< Its position in the first world state.
  double end_x_m = 0.0, end_y_m = 0.0;      ///< ... and in the last one it was alive in.
  double path_length_m = 0.0;            ///< Sum of the distances between its positions tick to tick.
  /// Formation error, measured as the simulator measures it (sim::Simulation::measure):
  /// the ticks at which it kept a station, the sum and the largest distance to it, and
  /// the ticks at which that distance was over the slop.
  std::uint64_t formation_samples = 0;
  double formation_error_sum_m = 0.0;
  double formation_error_max_m = 0.0;
  std::uint64_t out_of_formation_samples = 0;
  std::uint64_t obstacle_collisions = 0;  ///< Contacts begun with obstacles and walls (the last state's count).
  std::uint64_t robot_collisions = 0;     ///< Contacts begun with other robots.
  bool alive_at_end = false;
  /// The teleautonomy tasks: the ticks it spent in each FSA state, by the state's name.
  std::map<std::string, std::int64_t> state_steps;
};

/// A logged run.
struct RunTrace {
  std::string mission_name;
  double formation_spacing_m = 0.0, formation_slop_m = 0.0, arrival_radius_m = 0.0;  ///< From the run description.
  std::vector<RobotTrace> robots;  ///< In the run description's order.
  std::uint64_t states = 0;        ///< World states read (ticks).
  double end_time_s = 0.0;         ///< Mission time of the last world state.
  bool completed = false;          ///< The log holds "mission completed".
  double completed_time_s = -1.0;  ///< Its mission time; -1 when not completed.
  int steps_done = 0;              ///< Steps reported done.
  /// The teleautonomy tasks (docs/teleautonomy-tasks.md): attractors in the world and
  /// delivered, when the last was (-1: never), the share of the mission area grazed
  /// (-1 without the area) and the robots in the pen at the end.
  int attractors = 0, delivered = 0;
  double all_delivered_s = -1.0;
  double grazed_pct = -1.0;
  int penned = 0;
};

/// Reads the log at `path` into `*trace`. False (with `error`, naming the file) when
/// it cannot be read, holds no run description (COHORT/MLAB/RUN) or a damaged message.
bool trace_log(const std::string& path, RunTrace* trace, std::string* error);

}  // namespace cohort::mlab
