#pragma once
/// The hardware a robot executable drives itself, chosen on its command line with
/// `--hw KIND:DEVICE[,KEY=VALUE...]` (docs/hardware.md). A driver library registers
/// the kinds it knows; robot_main opens the one asked for, which then serves the
/// robot's perceptions and takes its commands on the robot's own LCM from a thread of
/// its own, until it is destroyed (leaving its device in its safe state). The robot's
/// host polls its fault: while the device cannot be driven the robot announces its
/// death ("fault: ...") and keeps silent; once it can again, the robot is born again.
///
/// The runtime knows no driver and no serial library: the drivers are linked into the
/// robot executables (cmake/CohortCnl.cmake links the registration of Cohort's own).

#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/runtime/teammate_source.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::runtime::lcm {

class RobotHardware {
 public:
  virtual ~RobotHardware() = default;
  /// True while the device cannot be driven; then `why` (when not null) says why.
  /// Safe to call from any thread; does not allocate unless `why` is given.
  virtual bool faulted(std::string* why) const = 0;
};

/// What a kind is opened with.
struct HardwareRequest {
  std::int32_t robot_id = 0;
  std::string lcm_url;      ///< The robot's LCM ("" LCM's default).
  double rate_hz = 10.0;    ///< The robot's control rate: perceptions go out at it.
  std::string spec;         ///< What follows "KIND:" in --hw.
  /// The robot's team key (--team-key), or null: the driver takes mission steps and
  /// the joystick only signed with it (docs/security.md). Outlives the hardware.
  const TeamKey* team_key = nullptr;
  CommandGate::Log auth_log;  ///< Where the first refusals are told.
  /// Where the controller wants its teammates from: `sensed` asks the hardware for
  /// what its own sensors see of them (a Nomad's vision board), or a refusal.
  TeammateSource teammate_source = TeammateSource::reported;
};

using HardwareOpener = std::unique_ptr<RobotHardware> (*)(const HardwareRequest& request, std::string* error);

/// A kind of hardware `--hw` takes.
struct HardwareKind {
  std::string kind;    ///< "nomad150"
  std::string usage;   ///< "nomad150:DEVICE[,baud=N][,...]", for --help.
  /// Opens the device and starts serving it; null with `error` when the spec is wrong
  /// or the device cannot be opened.
  HardwareOpener open = nullptr;
};

/// Adds a kind (a driver library does, once, as the program starts). False when a
/// kind of that name is there already, or it has no opener.
bool register_hardware_kind(const HardwareKind& kind);
/// The kinds registered, in the order they were.
const std::vector<HardwareKind>& hardware_kinds();
/// The kind named `kind`, or null.
const HardwareKind* find_hardware_kind(std::string_view kind);

}  // namespace cohort::runtime::lcm
