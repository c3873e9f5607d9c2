#pragma once
/// The clock interface the executive reads time from, so the same loop runs on the
/// wall clock, a test's hand-stepped clock, or a simulator's lockstep clock.

#include <cstdint>

namespace cohort::runtime::exec {

/// A monotonic time source in integer nanoseconds. Implementations: SteadyClock (the
/// machine's monotonic clock), ManualClock (tests), ExternalTickClock (lockstep with a
/// simulator). Not copyable: an executive holds a reference to the clock it was given.
class Clock {
 public:
  virtual ~Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;

  /// The current time, ns, on this clock's own epoch. Never decreases between calls.
  /// Never allocates, throws or blocks.
  virtual std::int64_t now_ns() const = 0;

  /// Waits until `now_ns() >= deadline_ns` where the clock can wait (SteadyClock blocks,
  /// ManualClock jumps forward to the deadline); a clock driven from outside
  /// (ExternalTickClock) returns at once, so callers must check `now_ns()` afterwards.
  /// Returns at once when the deadline has already passed.
  virtual void sleep_until(std::int64_t deadline_ns) = 0;

 protected:
  Clock() = default;
};

}  // namespace cohort::runtime::exec
