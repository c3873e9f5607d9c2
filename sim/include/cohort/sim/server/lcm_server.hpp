#pragma once
/// The simulation server's side of LCM: it publishes each robot's perception and the
/// clock, takes commands, follows births, heartbeats and deaths, takes the console's
/// mission steps (COHORT/ROBOT/<id>/MISSION: the perception the robot next gets
/// carries the step), and obeys simulator control (pause, resume, single step, reset,
/// speed factor, quit).
///
/// Lockstep: a tick waits until every live robot has answered that tick's
/// perception (its command echoes the perception time) or the command timeout runs
/// out; a robot that misses is unresponsive, and lost after several misses in a row,
/// and the run goes on without it. A robot slow to answer gets its perception again
/// (`resend_after_s`), which the robot host answers with the same command. Real
/// time: ticks follow the wall clock (times the speed factor) and act on the latest
/// command of each robot.

#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/sim/server/fault_plan.hpp"
#include "cohort/sim/server/roster.hpp"
#include "cohort/sim/server/simulation.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <span>
#include <vector>

namespace lcm {
class LCM;
}

namespace cohort::sim {

struct LcmServerConfig {
  /// The run's LCM ("" is LCM's default). On udpm each robot's perceptions and
  /// commands go on its link port (lcmtypes::robot_link_url: the run's port + 1 + id).
  std::string lcm_url;
  bool lockstep = true;
  double command_timeout_s = 2.0;   ///< Lockstep: how long a tick waits for commands.
  /// Lockstep: a robot that has not answered this long after its perception gets the
  /// same perception again, and again at this interval until the command timeout
  /// (0: never). UDP may lose a perception or a command; without this, one lost
  /// datagram costs a whole command timeout. 0, or at least 0.001.
  double resend_after_s = 0.05;
  int lost_after_misses = 3;        ///< Missed ticks in a row before a robot is lost.
  double wait_births_s = 30.0;      ///< How long to wait for every robot to announce itself.
  double speed_factor = 1.0;        ///< Real time: simulated seconds per wall second.
  /// Real time: a robot whose commands stop coming for this long (simulated seconds)
  /// is stopped, as a vehicle's command timeout stops it (a robot cut off, frozen).
  double command_hold_s = 1.0;
  /// Use this instance instead of opening lcm_url (mlab, tests); it carries the links
  /// too unless lcm_url names the udpm URL it was opened on.
  ::lcm::LCM* shared_lcm = nullptr;
  /// Loss and partitions put in on purpose (fault_plan.hpp); kills and freezes are
  /// for whoever holds the processes.
  FaultPlan faults;
  std::uint64_t fault_seed = 1;     ///< The loss's draws.
  /// The team key (docs/security.md): mission steps, joysticks and controls are taken
  /// only signed with it, and the QUIT it sends is signed (null: as they come). The
  /// perceptions and commands of lockstep stay unsigned. Must outlive the server.
  const runtime::lcm::TeamKey* team_key = nullptr;
  runtime::lcm::CommandGate::Log auth_log;  ///< Where the first refusals are told.
  /// Where every robot's teammates come from, whatever its birth asks for
  /// (`--teammates`); unset: each robot's own choice (lcmt_robot_birth), reported
  /// until it is born.
  std::optional<runtime::TeammateSource> teammate_source;
};

struct LcmServerStats {
  std::uint64_t perceptions_sent = 0;
  std::uint64_t commands = 0;
  std::uint64_t late_commands = 0;    ///< For a tick already over (dropped).
  std::uint64_t malformed = 0;        ///< Failed to decode (wrong type, truncated): dropped.
  std::uint64_t missed_commands = 0;  ///< Robot-ticks that timed out.
  std::uint64_t perceptions_resent = 0;  ///< Lockstep: sent again to a robot slow to answer.
  std::uint64_t duplicate_commands = 0;  ///< A second answer for a tick already answered (dropped).
  std::uint64_t controls = 0;
  std::uint64_t held_stops = 0;          ///< Real time: robots stopped for want of commands.
  std::uint64_t missions = 0;          ///< Mission steps set on a robot of the world.
  std::uint64_t unknown_missions = 0;  ///< For a robot id the world does not have (dropped).
  std::uint64_t dropped_by_fault = 0;  ///< Perceptions and commands the fault plan dropped.
  runtime::lcm::AuthCounts auth;       ///< Steps, joysticks and controls taken and refused with the team key.
  /// Lockstep: for each command, microseconds from publishing the robot's perception
  /// to receiving its answer (wall clock: LCM, the robot's step and the way back;
  /// for a robot sent its perception again, from the first sending).
  std::vector<float> latencies_us;
};

class LcmServer {
 public:
  /// `simulation` must outlive the server (or be replaced with `set_simulation`).
  static std::unique_ptr<LcmServer> create(Simulation& simulation, const LcmServerConfig& config,
                                           std::string* error);
  ~LcmServer();

  /// Waits until every robot has announced itself (birth or heartbeat), or the
  /// timeout; returns whether all did. Robots still unseen are lost.
  bool wait_for_births(const std::atomic<bool>& stop);
  /// One tick (see above); false while paused (nothing advanced) or after QUIT.
  bool tick();
  /// Handles incoming messages for up to `timeout_ms` (pause, control, heartbeats).
  void spin(int timeout_ms);
  /// Tells the robot processes to quit.
  void publish_quit();
  /// The bus the server talks on (to publish beside it: the faults' events).
  ::lcm::LCM& bus();

  bool quit_requested() const;
  /// A RESET arrived: the owner rebuilds the simulation and calls set_simulation.
  bool reset_requested() const;
  /// Carries on with a new simulation (after a reset): same robots, tick 0.
  void set_simulation(Simulation& simulation);
  bool paused() const;
  const Roster& roster() const;
  const LcmServerStats& stats() const;
  /// Robots lost so far, in the order they were lost, with a reason each.
  const std::vector<std::pair<std::int32_t, std::string>>& lost() const;
  /// The robots' links on ports of their own (udpm), which the server handles while it
  /// waits: a log subscribed on them records the perceptions and the commands.
  std::span<::lcm::LCM* const> own_links() const;
  /// Robot `id`'s link (the run's LCM when the links share it); null for a robot the
  /// server does not serve. What goes on it before a tick reaches the robot before
  /// that tick's perception, in order (one socket): mlab puts parameter changes there.
  ::lcm::LCM* link(std::int32_t id) const;

 private:
  struct Impl;
  explicit LcmServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::sim
