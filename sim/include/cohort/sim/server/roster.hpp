#pragma once
/// The simulator's roll of robot processes: who has announced itself, who has
/// answered the current tick, who stopped answering. Pure bookkeeping (no LCM, no
/// clock of its own), so the lockstep rules are testable on their own.

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::sim {

enum class RobotLiveness : std::uint8_t {
  expected,      ///< In the world, no birth or heartbeat seen yet.
  alive,         ///< Announced and answering.
  unresponsive,  ///< Missed the command timeout on a tick; still waited for, briefly.
  lost,          ///< Missed `lost_after_misses` ticks in a row, or died: no longer waited for.
};

struct RosterConfig {
  int lost_after_misses = 3;  ///< Consecutive missed ticks before a robot is lost.
};

class Roster {
 public:
  explicit Roster(const RosterConfig& config = {}) : config_(config) {}

  /// Adds a robot the world holds. Ids are unique; a second add is ignored.
  void expect(std::int32_t id);
  /// A birth or a heartbeat: the process is there. A lost robot stays lost.
  void on_presence(std::int32_t id);
  /// A death message, or the process was seen to exit.
  void on_death(std::int32_t id, const std::string& reason);
  /// A command for `tick` arrived. Returns false for an unknown robot or another tick.
  bool on_command(std::int32_t id, std::uint64_t tick);

  /// Starts waiting for `tick`'s commands.
  void begin_tick(std::uint64_t tick);
  /// True when every robot still waited for (alive, unresponsive) has answered.
  bool tick_complete() const;
  /// The tick's timeout ran out: every robot that did not answer is unresponsive,
  /// or lost after `lost_after_misses` in a row. Returns how many missed.
  int end_tick_timeout();

  /// True when every expected robot has been seen (birth or heartbeat) or is lost.
  bool all_present() const;

  struct Entry {
    std::int32_t id = -1;
    RobotLiveness liveness = RobotLiveness::expected;
    bool answered = false;       ///< For the current tick.
    int consecutive_misses = 0;
    std::uint64_t missed_ticks = 0;
    std::string lost_reason;
  };
  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* find(std::int32_t id) const;
  std::size_t count(RobotLiveness liveness) const;

 private:
  Entry* lookup(std::int32_t id);
  RosterConfig config_;
  std::vector<Entry> entries_;  // in the order expected
  std::uint64_t tick_ = 0;
};

}  // namespace cohort::sim
