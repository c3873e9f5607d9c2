#pragma once
/// What the console says to robots, taken off LCM once for every perception
/// producer (the simulator's server, the hardware drivers' BodyServer): each robot's
/// mission step (COHORT/ROBOT/<id>/MISSION) and each unit's teleautonomy vector
/// (COHORT/TEAM/<unit>/TELEOP). A producer fills both into the perception it sends.

#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/runtime/perception.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_teleautonomy.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace lcm {
class LCM;
class ReceiveBuffer;
}  // namespace lcm

namespace cohort::body {

struct TeamInboxStats {
  std::uint64_t missions = 0;          ///< Mission steps taken for one of the robots.
  std::uint64_t unknown_missions = 0;  ///< For a robot id not served here (dropped).
  std::uint64_t teleops = 0;           ///< Teleautonomy messages taken.
  std::uint64_t malformed = 0;         ///< Failed to decode, or out of range (dropped).
  runtime::lcm::AuthCounts auth;       ///< Taken and refused with the team key.
};

class TeamInbox {
 public:
  /// Called with each new mission step of one of the robots, as it arrives.
  using MissionSink = std::function<void(std::int32_t robot_id, const runtime::MissionStep& step)>;

  /// Serves the robots `robot_ids`; subscribes on `bus`, which must outlive the inbox.
  /// With `team_key` (null: none; must outlive the inbox) it takes only steps and
  /// joysticks signed with it, and tells the first refusals to `auth_log`.
  TeamInbox(::lcm::LCM& bus, const std::vector<std::int32_t>& robot_ids, MissionSink sink = {},
            const runtime::lcm::TeamKey* team_key = nullptr, runtime::lcm::CommandGate::Log auth_log = {});
  TeamInbox(const TeamInbox&) = delete;
  TeamInbox& operator=(const TeamInbox&) = delete;

  /// Sets `out.mission` to robot `id`'s latest step (none before any) and `out.teleop`
  /// to its unit's joystick (inactive when the unit has none, or the robot no step).
  void fill(std::int32_t id, runtime::Perception& out) const;
  /// Robot `id`'s latest step, or null before any (or for a robot not served here).
  const runtime::MissionStep* mission(std::int32_t id) const;
  /// The joystick of robot `id`'s unit; inactive when there is none.
  runtime::Teleautonomy teleop(std::int32_t id) const;
  const TeamInboxStats& stats() const { return stats_; }

 private:
  void on_mission(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_teleop(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  struct Slot {
    bool has_step = false;
    runtime::MissionStep step;
    std::string unit;
  };
  Slot* slot(std::int32_t id);
  const Slot* slot(std::int32_t id) const;

  bool admit(const ::lcm::ReceiveBuffer* rb, const std::string& channel, std::span<const std::uint8_t>* message);

  MissionSink sink_;
  runtime::lcm::CommandGate gate_;
  std::vector<std::int32_t> slot_of_id_;  // robot id -> index in slots_, -1 if not served
  std::vector<Slot> slots_;
  std::map<std::string, runtime::Teleautonomy, std::less<>> teleop_by_unit_;
  lcmt_mission_step mission_message_;  // decoded into, storage reused
  TeamInboxStats stats_;
};

}  // namespace cohort::body
