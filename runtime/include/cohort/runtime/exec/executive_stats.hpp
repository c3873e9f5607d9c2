#pragma once
/// A snapshot of the executive's loop counters, for the status and heartbeat messages.

#include <cstdint>

namespace cohort::runtime::exec {

/// Loop timing since `start()`. A step is one cycle: the time from its start to the end
/// of its last task, on the executive's timing clock, rounded up to whole us.
struct Stats {
  /// Cycles run.
  std::uint64_t cycles = 0;
  /// Cycles skipped because the loop fell a whole period or more behind (never in
  /// lockstep `tick`).
  std::uint64_t slips = 0;
  /// Cycles whose step took longer than the period.
  std::uint64_t overrun_cycles = 0;
  /// Task calls that took longer than their budget, summed over all tasks.
  std::uint64_t task_overruns = 0;
  /// Step time of the latest cycle, us.
  std::int64_t last_step_us = 0;
  /// Longest step time so far, us.
  std::int64_t max_step_us = 0;
  /// Fraction of the period the latest step used (1.0 = the whole period; above 1 on an
  /// overrun cycle).
  double last_load = 0.0;
  /// Highest load so far.
  double max_load = 0.0;
};

}  // namespace cohort::runtime::exec
