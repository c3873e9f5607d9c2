#pragma once
/// A hand-stepped Clock for tests: time moves only when the test moves it, so a loop
/// under test runs instantly and the same way every time.

#include <cstdint>

#include "cohort/runtime/exec/clock.hpp"

namespace cohort::runtime::exec {

/// Time stands still until `advance`, `set` or `sleep_until` moves it forward; it never
/// moves backwards. Single-threaded: meant for tests (a task under test may call
/// `advance` to simulate taking time).
class ManualClock final : public Clock {
 public:
  /// Starts at `start_ns` (default 0).
  explicit ManualClock(std::int64_t start_ns = 0) : now_ns_(start_ns) {}

  /// The time last set, ns.
  std::int64_t now_ns() const override { return now_ns_; }
  /// Jumps forward to `deadline_ns` (no real waiting); a past deadline leaves time as is.
  void sleep_until(std::int64_t deadline_ns) override;

  /// Moves time forward by `delta_ns` >= 0. A negative step is refused (returns false,
  /// time unchanged): the clock is monotonic.
  bool advance(std::int64_t delta_ns);
  /// Sets time to `time_ns` >= now_ns(). An earlier time is refused (returns false).
  bool set(std::int64_t time_ns);

 private:
  std::int64_t now_ns_;
};

}  // namespace cohort::runtime::exec
