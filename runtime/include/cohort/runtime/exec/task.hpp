#pragma once
/// What a task in the executive's table is (name, rate, budget, body) and the counters
/// kept for it, after ArduPilot's scheduler table.

#include <cstdint>
#include <string_view>

#include "cohort/runtime/exec/task_fn.hpp"

namespace cohort::runtime::exec {

/// One row of the task table, given to `Executive::add_task`:
/// `exec.add_task({"step", 10.0, 5000, TaskFn::of(step)})`.
struct TaskSpec {
  /// Unique, non-empty name; copied by `add_task`.
  std::string_view name;
  /// How often the task runs, Hz: > 0 and a whole divisor of the executive's rate
  /// (10 Hz base: 10, 5, 2, 1, 0.5, ... are allowed; 3 and 20 are not).
  double rate_hz = 0.0;
  /// Run time allowed per call, us: > 0 and at most the executive's period. A call that
  /// takes longer is counted as an overrun (it is not interrupted).
  std::int64_t budget_us = 0;
  /// The body; must not be empty.
  TaskFn fn;
};

/// A snapshot of one task's counters. Run times are measured on the executive's timing
/// clock and rounded up to whole us, so `last_run_us > budget_us` exactly when the run
/// was an overrun.
struct TaskStats {
  /// The task's name (points into the executive; valid while it lives).
  std::string_view name;
  /// The task's rate, Hz, as given.
  double rate_hz = 0.0;
  /// The task's budget, us, as given.
  std::int64_t budget_us = 0;
  /// Runs the task every `divisor` base cycles (executive rate / task rate).
  std::uint64_t divisor = 0;
  /// Calls so far.
  std::uint64_t runs = 0;
  /// Calls that took longer than `budget_us`.
  std::uint64_t overruns = 0;
  /// Run time of the latest call, us (0 before the first).
  std::int64_t last_run_us = 0;
  /// Longest run time so far, us.
  std::int64_t max_run_us = 0;
};

}  // namespace cohort::runtime::exec
