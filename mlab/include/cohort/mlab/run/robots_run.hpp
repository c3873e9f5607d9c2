#pragma once
/// `mlab run --robots`: a plan carried out with robots that run on their own (on
/// their own computers, anywhere LCM reaches), and no simulator of mlab's. mlab waits
/// for as many robots as the plan has to announce themselves, gives them the plan's
/// robots in the order of their ids (or by name, when a robot was started with
/// `--name` set to a plan robot's name), and sends each its unit's mission steps on
/// its MISSION channel, again every second until the step changes. It follows them
/// through their status reports (position, perception time) and heartbeats; a robot
/// silent for `lost_after_s` is reported lost with its last position.

#include "cohort/odl/scene.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/mlab/run/run_observer.hpp"
#include "cohort/mlab/run/run_operator.hpp"
#include "cohort/mlab/run/run_result.hpp"
#include "cohort/mlab/run/team_key_setup.hpp"

#include <atomic>
#include <ostream>
#include <string>

namespace cohort::mlab {

struct RobotsRunOptions {
  std::string lcm_url;
  double wait_births_s = 30.0;   ///< Wall time to wait for the robots to announce themselves.
  double lost_after_s = 3.0;     ///< Wall time without a heartbeat or status after which a robot is lost.
  double max_time_s = 7200.0;    ///< Mission time after which the run stops, failed.
  /// The world's obstacles when mlab knows them (--emulate: the emulated world's,
  /// the random field's included), drawn instead of the overlay's alone.
  std::vector<odl::CircleObstacle> known_obstacles;
  double resend_period_s = 1.0;  ///< Mission steps are sent again this often (UDP may drop one).
  ExecutorConfig executor;
  std::string log_path;
  std::string picture_png, picture_svg;
  bool quiet = false;
  RunObserver* observer = nullptr;  ///< Watches the run (the web console); null: none.
  /// The operator, if any (docs/operator.md). The robots move personality sliders
  /// with their own personality files (their --personality).
  RunOperator operator_setup;
  /// The robots were put at their START places (emulated ones, mlab run --emulate):
  /// no note that START cannot move them.
  bool placed_at_start = false;
  TeamKeySetup team_key;  ///< The team key (--team-key): steps, joysticks and changes go out signed.
};

/// Runs `plan` with the robots out there. Mission time is the robots' own (the
/// latest perception time they report: wall time on a robot, simulated time when a
/// simulator feeds them). False (with `error`) when the run could not start: LCM
/// does not open, or too few robots announced themselves.
bool run_with_robots(const Plan& plan, const RobotsRunOptions& options, const std::atomic<bool>& stop,
                     std::ostream& out, std::ostream& err, RunResult* result, std::string* error);

}  // namespace cohort::mlab
