#pragma once
/// Hosts one controller as a robot process on LCM: announces its birth, steps the
/// controller for each perception (lockstep) or at its rate (real time), publishes
/// the command, heartbeats with its loop statistics, its status (where it is, the
/// mission step it carries out, its FSA state, its parameters and personality
/// traits) for the console, applies parameter changes (and says which it refuses,
/// and why, on COHORT/PARAMS/REFUSED), and announces its death when it stops. What a robot executable's main runs.

#include "cohort/runtime/controller.hpp"
#include "cohort/runtime/exec/clock.hpp"
#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/lcm/robot_hardware.hpp"
#include "cohort/runtime/params/personality.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace lcm {
class LCM;
}

namespace cohort::runtime::lcm {

struct RobotHostConfig {
  std::int32_t id = 0;
  /// The run's LCM: "" is LCM's default (udpm); "memq://" in tests. On udpm the
  /// perceptions and commands go on the robot's link port instead
  /// (lcmtypes::robot_link_url: the run's port + 1 + id).
  std::string lcm_url;
  double rate_hz = 10.0;        ///< Control rate (real-time mode) and the executive's base rate.
  bool lockstep = true;         ///< Step once per perception received (the simulator's clock).
  /// Wall-clock seconds between heartbeats; > 0, and a whole multiple of
  /// `status_period_s` when that is not 0 (both run in one task table).
  double heartbeat_period_s = 1.0;
  /// Wall-clock seconds between status messages (COHORT/ROBOT/<id>/STATUS); 0: none
  /// (publish_status() still sends one). Must be >= 0.
  double status_period_s = 0.2;
  std::string name;             ///< For the birth message; defaults to the controller's name.
  std::string robot_type;       ///< "holonomic", "nomad150", ...
  /// A personality file's sliders the console may move, if any; they win over the
  /// controller's own traits of the same title. Must outlive create().
  const Personality* personality = nullptr;
  /// When set, the host uses this LCM instead of opening `lcm_url` (a memq:// test
  /// shares one instance between the host and its peer), and for its link as well
  /// unless `lcm_url` names the udpm URL it was opened on. Must outlive the host.
  ::lcm::LCM* shared_lcm = nullptr;
  /// The wall clock heartbeats and status run on (tasks of an executive of their own,
  /// whatever clock the controller steps on); null: a steady clock. Tests pass a
  /// ManualClock and step it by hand. Must outlive the host.
  exec::Clock* wall_clock = nullptr;
  /// The device the robot drives itself (`--hw`), if any; must outlive the host. While
  /// it is faulted the robot announces its death ("fault: <why>"), steps nothing and
  /// sends no heartbeat or status; once it is not, the robot is born again and steps
  /// on the next perception. A robot whose device is faulted at the start keeps silent
  /// until it is not.
  const RobotHardware* hardware = nullptr;
  /// Wall-clock seconds the robot goes on without hearing from its console (its
  /// mission steps on COHORT/ROBOT/<id>/MISSION, which a console out there sends again
  /// every second) once it has heard from one; 0: for ever. Then a simulated robot
  /// announces its death ("console silent for S s") and its host quits; a robot on
  /// hardware announces it ("...: stopped, waiting for it"), steps nothing (its device's
  /// command timeout stops the vehicle), keeps its heartbeat, and is born again when the
  /// console is heard from. Must be >= 0.
  double console_timeout_s = 10.0;
  /// The team key (docs/security.md): when set, parameter and personality changes and
  /// the simulator's controls are taken only signed with it, and the others are counted
  /// (RobotHostStats::auth, the status's `auth`) and the first few told to `auth_log`.
  /// Null: taken as they come. Must outlive the host.
  const TeamKey* team_key = nullptr;
  CommandGate::Log auth_log;
};

/// Counters a test or the heartbeat can read.
struct RobotHostStats {
  std::uint64_t perceptions = 0;   ///< Perceptions decoded.
  std::uint64_t commands = 0;      ///< Commands published.
  /// Lockstep: perceptions that came again for the tick already stepped (the server
  /// re-sends when an answer is slow to come, as UDP may lose either): answered with
  /// the same command again, without stepping the controller twice.
  std::uint64_t repeated_commands = 0;
  std::uint64_t malformed = 0;     ///< Messages that failed to decode (dropped).
  std::uint64_t parameter_changes = 0;
  std::uint64_t refused_parameter_changes = 0;
  std::uint64_t heartbeats = 0;
  std::uint64_t statuses = 0;      ///< Status messages published.
  std::uint64_t hardware_faults = 0;  ///< Times the robot's device became faulted (each announced as a death).
  std::uint64_t console_silences = 0;  ///< Times the console went silent for console_timeout_s.
  AuthCounts auth;                    ///< Command-like messages taken and refused with the team key.
};

class RobotHost {
 public:
  /// `controller` must outlive the host. Refuses (nullptr, with a message) an
  /// invalid configuration or an LCM URL that does not open.
  static std::unique_ptr<RobotHost> create(Controller& controller, const RobotHostConfig& config,
                                           std::string* error);
  ~RobotHost();
  RobotHost(const RobotHost&) = delete;
  RobotHost& operator=(const RobotHost&) = delete;

  /// Runs until `stop` is set or the simulator sends QUIT; announces birth first and
  /// death last (with `death_reason`). Returns 0, or 1 if LCM failed while running.
  int run(const std::atomic<bool>& stop);
  /// Handles what has arrived within `timeout_ms` and steps if due; for tests.
  void spin_once(int timeout_ms);
  void announce_birth();
  void announce_death(const std::string& reason);
  /// Publishes the status now: the pose, speed, time and mission step of the
  /// perception last stepped on, the FSA state of the command that answered it, and
  /// the loop counters. The host calls it every `status_period_s`; tests call it
  /// directly. Does not allocate once the labels have been seen.
  void publish_status();

  const RobotHostStats& stats() const;
  bool quit_requested() const;
  /// Whether the robot is silent because its device is faulted.
  bool suspended() const;
  /// Whether the robot stopped because its console went silent (hardware: it waits).
  bool console_silent() const;

 private:
  struct Impl;
  explicit RobotHost(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The whole main of a robot executable: parses `--id N --lcm-url URL --rate HZ
/// [--realtime] [--seed N] [--personality FILE] [--param key=value ...] [--name S]
/// [--robot-type S] [--hw KIND:DEVICE[,...]] [--team-key FILE]` (also --help, and --version: the
/// executable's name and Cohort's version), makes the controller with
/// `make(seed, &error)`, applies the parameters, opens the hardware asked for (a kind
/// registered with register_hardware_kind; it runs in real time, and the robot type
/// defaults to the kind), and runs the host until SIGINT/SIGTERM or QUIT. Exit status:
/// 0 ok, 1 runtime failure or a team key file that is no key (or others may read it),
/// 2 usage, a refused parameter, hardware that cannot be opened or a team key file that
/// cannot be read.
using ControllerFactory = std::unique_ptr<Controller> (*)(std::uint64_t seed, std::string* error);
int robot_main(int argc, char** argv, ControllerFactory make);

}  // namespace cohort::runtime::lcm
