#pragma once
/// Serves one or more bodies (hardware drivers, test bodies) to their robot
/// executables over LCM, in real time: each cycle it reads every body's sensors,
/// adds the robot's mission step and its unit's joystick (TeamInbox), and publishes
/// the perception; each command that comes back goes to its body. A robot whose
/// controller goes quiet for `command_timeout_s`, or dies, has its body put in the
/// safe state until its next command; so does a body whose sensors fail. Teammates
/// come as they would over a radio: every other robot's own report of where it is
/// (its status, TeammateReports), unless a body sees them itself.
///
/// The robots run as usual with `--realtime`: they step at their own rate on the
/// latest perception. Time runs on an injected clock (a steady clock on a robot, a
/// manual one in tests), through the executive's task table.

#include "cohort/body/body.hpp"
#include "cohort/body/team_inbox.hpp"
#include "cohort/runtime/exec/clock.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lcm {
class LCM;
}

namespace cohort::body {

struct BodyServerConfig {
  /// The run's LCM ("" is LCM's default). On udpm each body's perceptions and commands
  /// go on its robot's link port (lcmtypes::robot_link_url: the run's port + 1 + id).
  std::string lcm_url;
  /// Tests: use this instance instead of opening lcm_url, for the links as well unless
  /// lcm_url names the udpm URL it was opened on.
  ::lcm::LCM* shared_lcm = nullptr;
  double rate_hz = 10.0;           ///< Perceptions per second, > 0.
  /// A body whose robot has sent no command for this long is put in the safe state,
  /// s; > 0. (The first command is waited for as long as it takes.)
  double command_timeout_s = 1.0;
  /// Each perception gets the other robots as their status reports place them (after
  /// whatever teammates the body's own sensors saw). False: the body's own alone.
  bool teammates_from_status = true;
  /// A status report older than this gives no teammate, s; > 0.
  double teammate_max_age_s = 10.0;
  /// The team key: mission steps and joysticks are taken only signed with it (null:
  /// as they come; docs/security.md). Must outlive the server.
  const runtime::lcm::TeamKey* team_key = nullptr;
  runtime::lcm::CommandGate::Log auth_log;  ///< Where the first refusals are told.
};

/// A body and the robot id whose executable drives it.
struct BoundBody {
  std::int32_t robot_id = -1;
  Body* body = nullptr;  ///< Must outlive the server.
};

struct BodyServerStats {
  std::uint64_t cycles = 0;
  std::uint64_t perceptions_sent = 0;
  std::uint64_t commands = 0;          ///< Commands given to a body.
  std::uint64_t malformed = 0;         ///< Commands that failed to decode or named the wrong id.
  std::uint64_t sense_failures = 0;
  std::uint64_t safe_stops = 0;        ///< Times a body was put in the safe state.
};

class BodyServer {
 public:
  /// Refuses (null, with a message) no bodies, a null body, a negative or repeated
  /// id, rates that are not > 0, or an LCM URL that does not open. `clock` must
  /// outlive the server.
  static std::unique_ptr<BodyServer> create(const std::vector<BoundBody>& bodies, const BodyServerConfig& config,
                                            runtime::exec::Clock& clock, std::string* error);
  ~BodyServer();
  BodyServer(const BodyServer&) = delete;
  BodyServer& operator=(const BodyServer&) = delete;

  /// Handles what arrives within `timeout_ms`, then runs a cycle if one is due.
  void spin_once(int timeout_ms);
  /// Spins until `stop` reads true, then puts every body in the safe state.
  void run(const std::atomic<bool>& stop);
  /// Whether robot `id`'s body is in the safe state (it starts there).
  bool safe(std::int32_t id) const;
  const BodyServerStats& stats() const;
  const TeamInbox& inbox() const;

 private:
  struct Impl;
  explicit BodyServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::body
