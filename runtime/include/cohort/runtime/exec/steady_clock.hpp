#pragma once
/// The wall-clock backend of Clock: std::chrono::steady_clock, for robots running in
/// real time.

#include <cstdint>

#include "cohort/runtime/exec/clock.hpp"

namespace cohort::runtime::exec {

/// std::chrono::steady_clock in ns (its epoch is unspecified, typically boot time).
/// `sleep_until` really blocks the calling thread until the deadline.
class SteadyClock final : public Clock {
 public:
  SteadyClock() = default;

  /// steady_clock::now() in ns since the steady clock's epoch.
  std::int64_t now_ns() const override;
  /// Blocks until `now_ns() >= deadline_ns`; returns at once for a past deadline.
  void sleep_until(std::int64_t deadline_ns) override;
};

}  // namespace cohort::runtime::exec
