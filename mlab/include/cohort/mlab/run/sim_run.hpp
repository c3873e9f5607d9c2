#pragma once
/// `mlab run`: a plan carried out in the embedded simulator, with the robots as
/// separate processes over LCM in lockstep (each tick waits for every live robot's
/// command), or as controllers stepped in mlab's own process (`--inproc`). Either
/// way the same seed gives the same run, bit for bit.

#include "cohort/sim/server/fault_plan.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/mlab/run/robot_executables.hpp"
#include "cohort/mlab/run/run_observer.hpp"
#include "cohort/mlab/run/run_pacer.hpp"
#include "cohort/mlab/run/run_operator.hpp"
#include "cohort/mlab/run/run_result.hpp"
#include "cohort/mlab/run/team_key_setup.hpp"
#include "cohort/mlab/run/world_setup.hpp"
#include "cohort/runtime/controller.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

namespace cohort::mlab {

/// Makes the default robot's controller, for --inproc.
using ControllerFactory = std::unique_ptr<runtime::Controller> (*)(std::uint64_t seed, std::string* error);

struct SimRunOptions {
  bool inproc = false;
  std::string lcm_url;              ///< Robot processes: LCM's URL ("" is LCM's default).
  double command_timeout_s = 2.0;   ///< Lockstep: how long a tick waits for commands.
  double resend_after_s = 0.05;     ///< Lockstep: a perception unanswered this long is sent again.
  double wait_births_s = 30.0;      ///< How long to wait for the robot processes to start.
  double max_time_s = 7200.0;       ///< Mission time after which the run stops, failed.
  std::uint64_t seed = 1;           ///< Sensors get it; robot n gets seed + n.
  ExecutorConfig executor;
  WorldOptions world;
  std::vector<ResolvedKind> kinds;  ///< From resolve_executables, one per Plan::kinds.
  ControllerFactory default_controller = nullptr;  ///< For --inproc.
  std::string log_path;             ///< The LCM log; "" for none.
  std::string picture_png, picture_svg;  ///< "" for none.
  bool quiet = false;               ///< No progress lines (the summary still prints).
  RunObserver* observer = nullptr;  ///< Watches the run (the web console); null: none.
  RunPacer* pacer = nullptr;        ///< Paces it (--realtime, pause); null: as fast as it goes.
  RunOperator operator_setup;       ///< The operator, if any (docs/operator.md).
  sim::FaultPlan faults;            ///< Robot processes: faults put in on purpose (--fault).
  TeamKeySetup team_key;            ///< Robot processes: the team key (--team-key); none in process.
  /// Every robot's teammates from here (--teammates), whatever its configuration
  /// wants; unset: each robot's own (Controller::teammate_source, its birth message).
  std::optional<runtime::TeammateSource> teammate_source;
};

/// Runs `plan`; prints progress lines and the summary on `out`, problems on `err`.
/// False (with `error`) when the run could not be set up; otherwise true, with the
/// outcome in `result` (completed or not).
bool run_in_simulator(const Plan& plan, const SimRunOptions& options, const std::atomic<bool>& stop, std::ostream& out,
                      std::ostream& err, RunResult* result, std::string* error);

}  // namespace cohort::mlab
