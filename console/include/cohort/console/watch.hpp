#pragma once
/// `mlab watch [ADDR:]PORT`: a console for a team that is already running anywhere
/// LCM reaches, from what it says on LCM alone: the run's description
/// (COHORT/MLAB/RUN: the overlay, the world's obstacles, the robots' names), the
/// simulator's world states (COHORT/SIM/STATE) or the robots' STATUS reports, their
/// heartbeats and deaths, and mlab's progress reports (COHORT/MLAB/PROGRESS). The
/// pages' controls go to the run as `mlab send` sends them (COHORT/MLAB/SEND): a run
/// that listens (`mlab run --listen`) carries them out or refuses them, and each page
/// is answered from the run's record (COHORT/MLAB/OPERATOR).

#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/console/console_server.hpp"

#include <atomic>
#include <ostream>
#include <string>

namespace cohort::console {

struct WatchOptions {
  ConsoleServerConfig server;
  std::string lcm_url;        ///< "" is LCM's default.
  /// The mission (CMDL script), for its steps and overlay before the run's
  /// description comes (a watch started after the run); "": learnt from LCM.
  std::string mission_path;
  double lost_after_s = 3.0;  ///< Wall time without a word after which a robot is shown lost.
  double frame_rate_hz = 15.0;
  double answer_wait_s = 3.0;  ///< Wall time a page's action waits for the run's answer before it is refused.
  /// The team key (--team-key; docs/security.md): the pages' actions go to the run
  /// signed with it, as `mlab send --team-key` sends them. Null: unsigned. It is not
  /// the console's token, which the pages show to the console. Must outlive the watch.
  const runtime::lcm::TeamKey* team_key = nullptr;
};

/// Serves until `stop` is set. Prints where the console is on `out`, and what the
/// console logs (refused requests) on `err`. False, with `error`, when LCM does not
/// open, the mission cannot be read or the server cannot listen.
bool watch_team(const WatchOptions& options, const std::atomic<bool>& stop, std::ostream& out, std::ostream& err,
                std::string* error);

}  // namespace cohort::console
