#pragma once
/// The latency fault (`--fault latency=T[,jitter=J]`) for one robot, in mission time:
/// its perceptions are ones sensed a delay ago, its commands reach its vehicle a delay
/// after they answer. Each message's delay is T + uniform(-J, J), at least 0, in whole
/// control ticks, drawn from the robot's own stream (the run's seed and its id), so a
/// run is the same however the robots' answers interleave.

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/rng.hpp"

#include <cstdint>
#include <deque>
#include <utility>

namespace cohort::sim {

class LatencyLine {
 public:
  LatencyLine(double latency_s, double jitter_s, double tick_s, std::uint64_t seed);

  /// The delay of the next message, in ticks (>= 0).
  std::uint64_t draw_ticks();
  /// The longest delay a draw can give, in ticks.
  std::uint64_t max_ticks() const { return max_ticks_; }

  /// Keeps `command`, answered at `tick`, for the vehicle at `tick` + a drawn delay.
  void hold_command(std::uint64_t tick, const runtime::Command& command);
  /// The command the vehicle acts on at `tick`: the last held one due by then, taken
  /// out with every earlier one; false when none is due.
  bool due_command(std::uint64_t tick, runtime::Command* out);
  /// Drops every held command (the world was reset).
  void clear() { held_.clear(); }

 private:
  double latency_s_, jitter_s_, tick_s_;
  std::uint64_t max_ticks_;
  runtime::Rng rng_;
  std::deque<std::pair<std::uint64_t, runtime::Command>> held_;  // by the tick they are due
};

}  // namespace cohort::sim
