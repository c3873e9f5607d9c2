#pragma once
/// How a run ended, whatever carried it out, and the summary lines every run ends with.

#include "cohort/mlab/plan.hpp"
#include "cohort/runtime/lcm/command_gate.hpp"

#include <cstddef>
#include <cstdint>
#include <ostream>

namespace cohort::mlab {

struct RunResult {
  bool completed = false;
  std::size_t steps_done = 0;
  std::size_t steps_total = 0;
  double mission_time_s = 0.0;
  double wall_s = 0.0;
  std::uint64_t ticks = 0;
  std::uint64_t robot_collisions = 0;
  std::uint64_t obstacle_collisions = 0;
  std::size_t robots = 0;
  std::size_t robots_lost = 0;      ///< Out of the run at its end.
  std::size_t robots_rejoined = 0;  ///< Times a lost robot came back (--robots).
  std::uint64_t trajectory_hash = 0;
  bool simulated = true;              ///< False with --robots: no trajectory hash.
  std::uint64_t log_events = 0;
  /// Simulated: how well the units kept their formations, over the robot-ticks that
  /// had a station (none: 0 samples, and no line in the summary).
  std::uint64_t formation_samples = 0;
  double mean_formation_error_m = 0.0;
  double max_formation_error_m = 0.0;
  double out_of_formation_share = 0.0;  ///< Of those robot-ticks, farther than the slop.
  /// With a team key (--team-key): what mlab itself took and refused (mission steps,
  /// joysticks and controls its simulator hears, mlab send's requests), and what the
  /// robot processes report in their status. No line in the summary without a key.
  bool team_key = false;
  runtime::lcm::AuthCounts mlab_auth, robots_auth;
};

/// The summary lines every run ends with.
void print_summary(const Plan& plan, const RunResult& result, std::ostream& out);

}  // namespace cohort::mlab
