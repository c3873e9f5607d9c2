#pragma once
/// `mlab run --emulate nomad150|hummer`: the hardware path end to end on one machine. The
/// world mlab would simulate (the overlay's walls, obstacles and objects, and the SET
/// lines' random field) is written out as an overlay for nomad-emulator, which puts an
/// emulated Nomad 150 on a pty for every robot of the plan, at its START place; each
/// robot's executable then runs with `--hw nomad150:PTY,x=..,y=..,heading=..`, its
/// real driver on that pty (as patient with its base, `fault_after`, as the console is
/// with the robots, `lost_after_s`, and at least 3 s), and mlab carries the mission
/// out with them as `--robots` does, on the robots' own clock (real time).
/// With `hummer`, hummer-emulator puts a Hummer's PC104 stack and vehicle on a pty
/// for every robot at its START place (on open, flat ground: the Hummer senses no
/// obstacles), and each robot runs with `--hw hummer:serial=PTY,timeout=..,x=..,y=..,heading=..` (as patient
/// with its stack as with a Nomad).

#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/robot_executables.hpp"
#include "cohort/mlab/run/robots_run.hpp"
#include "cohort/mlab/run/run_result.hpp"
#include "cohort/mlab/run/world_setup.hpp"

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

namespace cohort::mlab {

struct EmulatedRunOptions {
  std::string kind = "nomad150";   ///< What is emulated: "nomad150" or "hummer".
  std::string emulator;            ///< nomad-emulator's path (hummer-emulator's for a Hummer).
  std::vector<ResolvedKind> kinds; ///< From resolve_executables, one per Plan::kinds.
  RobotsRunOptions robots;         ///< How the run goes once the robots are up.
  WorldOptions world;              ///< The world written for the emulator (its obstacle field, boundaries).
  std::uint64_t seed = 1;          ///< Robot n gets seed + n.
  /// Where the emulator's links and overlay go (a fresh folder under it is made and
  /// removed afterwards).
  std::string scratch_dir = "/tmp";
};

/// Runs `plan` on emulated Nomads (Hummers). False (with `error`) when the run could not be set
/// up: a robot with no START place, the emulator or a robot that cannot be started,
/// or what run_with_robots refuses.
bool run_emulated(const Plan& plan, const EmulatedRunOptions& options, const std::atomic<bool>& stop,
                  std::ostream& out, std::ostream& err, RunResult* result, std::string* error);

}  // namespace cohort::mlab
