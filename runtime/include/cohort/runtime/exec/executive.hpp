#pragma once
/// The fixed-rate executive: runs a table of tasks at whole divisors of a base rate on
/// an injected clock, counting overruns, slips and load (after ArduPilot's scheduler).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cohort/runtime/exec/clock.hpp"
#include "cohort/runtime/exec/executive_config.hpp"
#include "cohort/runtime/exec/executive_stats.hpp"
#include "cohort/runtime/exec/task.hpp"

namespace cohort::runtime::exec {

/// Runs cycles at `config.rate_hz`. Each cycle runs, in table order, every task whose
/// turn it is (a task of divisor d on base cycles 0, d, 2d, ...). Deadlines are
/// start + k * period; the first deadline is the start time.
///
/// Lifecycle: construct, `add_task` each task, `start()`, then drive it with `poll`
/// (or `run_for` / `run_until`, which poll and sleep on the clock) or, in lockstep,
/// with `tick`. `poll`, `tick` and the loops never allocate, throw or block (apart
/// from the clock's own `sleep_until` between cycles), provided the tasks do not.
///
/// Not thread-safe: call everything from the loop's thread; a status task in the table
/// is the place to read `stats()` for a heartbeat.
class Executive {
 public:
  /// Schedules and times tasks on `clock`, which must outlive the executive. An invalid
  /// `config` (see `validate`) leaves the executive refusing `add_task` and `start`
  /// with the validation message (`config_error()`).
  Executive(const ExecutiveConfig& config, Clock& clock);
  /// Schedules on `clock` but measures run times on `timing_clock`, e.g. an
  /// ExternalTickClock for the schedule in lockstep (simulated time does not pass
  /// while a task runs) and a SteadyClock to see the real CPU time each step took.
  Executive(const ExecutiveConfig& config, Clock& clock, Clock& timing_clock);

  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  /// False when the configuration failed validation.
  bool valid() const { return config_error_.empty(); }
  /// The validation message for an invalid configuration; empty when valid.
  const std::string& config_error() const { return config_error_; }
  /// The configuration given at construction.
  const ExecutiveConfig& config() const { return config_; }

  /// Adds a task to the end of the table. Refused (false, with a message in `*error`
  /// when not null) after `start()`, for an invalid configuration, an empty or duplicate
  /// name, a rate that is not finite, not > 0 or not a whole divisor of the base rate, a
  /// budget that is not > 0 or exceeds the period, an empty fn, or a full table.
  /// Allocates (the name) but never throws; call before `start()`.
  bool add_task(const TaskSpec& spec, std::string* error = nullptr);

  /// Starts the schedule: the first deadline is `clock.now_ns()`. Refused (false, with a
  /// message) for an invalid configuration, an empty task table, or a second start.
  bool start(std::string* error = nullptr);
  /// True once `start()` has succeeded.
  bool started() const { return started_; }

  /// Runs one cycle if `now_ns` has reached the next deadline; returns whether it did.
  /// On time (now < deadline + period) the cycle keeps the schedule: the next deadline
  /// is deadline + period. When now is a whole period or more past the deadline, the
  /// floor((now - deadline) / period) cycles missed are skipped and counted as slips,
  /// one cycle runs now, and the schedule re-anchors at now (next deadline now +
  /// period): there is never a burst of catch-up cycles. A task whose turn fell in a
  /// skipped cycle runs once in this cycle, then keeps its usual turns. False (and
  /// nothing done) before `start()`.
  bool poll(std::int64_t now_ns);

  /// Lockstep: runs exactly one cycle at `now_ns` (the simulator's tick time), whatever
  /// the time since the last one; never skips, never counts a slip. The next deadline
  /// becomes now + period. False (and nothing done) before `start()`.
  bool tick(std::int64_t now_ns);

  /// Polls with the clock's time and sleeps on the clock until the next deadline, until
  /// `cycles` cycles have run. Returns the cycles run: fewer when not started, or when
  /// the clock's `sleep_until` returned before the deadline (a clock that does not move
  /// by itself, such as ExternalTickClock: drive that with `tick`).
  std::uint64_t run_for(std::uint64_t cycles);
  /// As `run_for`, until `stop` reads true (checked before each poll). Returns the
  /// cycles run.
  std::uint64_t run_until(const std::atomic<bool>& stop);

  /// The base period, ns: round(1e9 / rate_hz) (0 for an invalid configuration).
  std::int64_t period_ns() const { return period_ns_; }
  /// When the next cycle is due, ns on the clock (meaningful after `start()`).
  std::int64_t next_deadline_ns() const { return next_deadline_ns_; }
  /// The scheduled time of the cycle running now, or of the latest one: its deadline
  /// (on time), the time it ran (after a slip) or the tick time (lockstep). Tasks read
  /// this as "the time of this step".
  std::int64_t cycle_time_ns() const { return cycle_time_ns_; }
  /// The base-cycle number of the cycle running now, or of the latest one, counting
  /// skipped cycles (0 for the first cycle).
  std::uint64_t cycle_index() const { return cycle_index_; }

  /// The loop counters so far.
  Stats stats() const { return stats_; }
  /// Tasks in the table.
  std::size_t task_count() const { return tasks_.size(); }
  /// One task's counters, in table order. Precondition: `index < task_count()`.
  TaskStats task_stats(std::size_t index) const;

 private:
  struct Task {
    std::string name;
    double rate_hz = 0.0;
    std::int64_t budget_us = 0;
    std::int64_t budget_ns = 0;
    std::uint64_t divisor = 1;
    std::uint64_t next_due_cycle = 0;
    TaskFn fn;
    std::uint64_t runs = 0;
    std::uint64_t overruns = 0;
    std::int64_t last_run_us = 0;
    std::int64_t max_run_us = 0;
  };

  std::uint64_t run_loop(std::uint64_t cycles, const std::atomic<bool>* stop);
  void run_cycle(std::int64_t cycle_time_ns, std::uint64_t cycle_index);

  ExecutiveConfig config_;
  std::string config_error_;
  Clock& clock_;
  Clock& timing_clock_;
  std::int64_t period_ns_ = 0;
  std::vector<Task> tasks_;
  bool started_ = false;
  std::int64_t next_deadline_ns_ = 0;
  std::uint64_t next_cycle_index_ = 0;
  std::int64_t cycle_time_ns_ = 0;
  std::uint64_t cycle_index_ = 0;
  Stats stats_;
};

}  // namespace cohort::runtime::exec
