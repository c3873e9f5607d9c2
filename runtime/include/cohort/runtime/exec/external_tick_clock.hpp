#pragma once
/// The lockstep backend of Clock: time is whatever the simulator's latest tick said,
/// so a robot executable runs on simulated time, as fast as the simulator steps.

#include <atomic>
#include <cstdint>

#include "cohort/runtime/exec/clock.hpp"

namespace cohort::runtime::exec {

/// Holds the simulation time of the latest tick. `sleep_until` never blocks: in lockstep
/// the executive is driven by `Executive::tick` on each simulator tick instead of
/// sleeping. `on_tick` may be called from another thread (e.g. the transport's receive
/// thread) than the one reading `now_ns`.
class ExternalTickClock final : public Clock {
 public:
  /// Starts at `start_ns` (default 0) until the first tick arrives.
  explicit ExternalTickClock(std::int64_t start_ns = 0) : now_ns_(start_ns) {}

  /// The simulation time of the latest accepted tick, ns.
  std::int64_t now_ns() const override;
  /// Returns at once: this clock only moves when the simulator ticks.
  void sleep_until(std::int64_t deadline_ns) override;

  /// Records a simulator tick at `sim_time_ns`. A tick earlier than the latest one is
  /// refused (returns false, time unchanged): the clock is monotonic. A repeated time is
  /// accepted. Counts accepted ticks in `ticks()`.
  bool on_tick(std::int64_t sim_time_ns);
  /// Ticks accepted so far.
  std::uint64_t ticks() const;

 private:
  std::atomic<std::int64_t> now_ns_;
  std::atomic<std::uint64_t> ticks_{0};
};

}  // namespace cohort::runtime::exec
