#include "cohort/runtime/exec/executive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "format_number.hpp"

namespace cohort::runtime::exec {
namespace {

// A slower task than this many base cycles per run is refused: its rate is almost
// certainly a unit mistake, and the divisor must fit llround's range.
constexpr double kMaxDivisor = 1e9;
// Relative slack when deciding that base rate / task rate is a whole number, so
// 10 / 0.1 (which is not exactly 100 in binary) still counts as 100.
constexpr double kRatioTolerance = 1e-9;

bool fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

// Run times are reported in whole us, rounded up, so that "reported > budget_us"
// agrees exactly with "measured ns > budget_us * 1000".
std::int64_t ceil_us(std::int64_t ns) { return (ns + 999) / 1000; }

}  // namespace

Executive::Executive(const ExecutiveConfig& config, Clock& clock)
    : Executive(config, clock, clock) {}

Executive::Executive(const ExecutiveConfig& config, Clock& clock, Clock& timing_clock)
    : config_(config), clock_(clock), timing_clock_(timing_clock) {
  if (!validate(config_, &config_error_)) return;
  period_ns_ = std::llround(1e9 / config_.rate_hz);
  // The whole table is reserved now so add_task never reallocates and the loop never
  // touches the allocator.
  tasks_.reserve(config_.max_tasks);
}

bool Executive::add_task(const TaskSpec& spec, std::string* error) {
  using detail::format_number;
  if (!valid()) return fail(error, config_error_);
  const std::string task = "task \"" + std::string(spec.name) + "\"";
  if (started_) return fail(error, task + ": tasks cannot be added after start()");
  if (spec.name.empty()) return fail(error, "task.name = \"\": must not be empty");
  for (const Task& existing : tasks_)
    if (existing.name == spec.name)
      return fail(error, task + ": a task of this name is already in the table");

  const std::string rate = task + ".rate_hz = " + format_number(spec.rate_hz);
  const std::string base = "executive.rate_hz = " + format_number(config_.rate_hz);
  if (!std::isfinite(spec.rate_hz)) return fail(error, rate + ": must be finite");
  if (spec.rate_hz <= 0.0) return fail(error, rate + ": must be > 0");
  const double ratio = config_.rate_hz / spec.rate_hz;
  if (ratio < 1.0 - kRatioTolerance) return fail(error, rate + ": must be at most " + base);
  if (ratio > kMaxDivisor + 0.5)
    return fail(error, rate + ": must be at least " + format_number(config_.rate_hz / kMaxDivisor) +
                           " (" + base + " / " + format_number(kMaxDivisor) + ")");
  const long long divisor = std::llround(ratio);
  if (std::fabs(ratio - static_cast<double>(divisor)) > kRatioTolerance * ratio)
    return fail(error, rate + ": must divide " + base + " evenly");

  const std::string budget = task + ".budget_us = " + std::to_string(spec.budget_us);
  if (spec.budget_us <= 0) return fail(error, budget + ": must be > 0");
  // budget_us * 1000 > period_ns, written so it cannot overflow.
  if (spec.budget_us > period_ns_ / 1000)
    return fail(error, budget + ": must be at most the executive period (" +
                           format_number(static_cast<double>(period_ns_) / 1000.0) + " us)");
  if (spec.fn.empty()) return fail(error, task + ".fn: must not be empty");
  if (tasks_.size() >= config_.max_tasks)
    return fail(error, task + ": the task table is full (executive.max_tasks = " +
                           std::to_string(config_.max_tasks) + ")");

  Task added;
  added.name = std::string(spec.name);
  added.rate_hz = spec.rate_hz;
  added.budget_us = spec.budget_us;
  added.budget_ns = spec.budget_us * 1000;
  added.divisor = static_cast<std::uint64_t>(divisor);
  added.fn = spec.fn;
  tasks_.push_back(std::move(added));
  return true;
}

bool Executive::start(std::string* error) {
  if (!valid()) return fail(error, config_error_);
  if (started_) return fail(error, "executive: already started");
  if (tasks_.empty()) return fail(error, "executive: the task table is empty; add_task before start()");
  next_deadline_ns_ = clock_.now_ns();
  next_cycle_index_ = 0;
  started_ = true;
  return true;
}

bool Executive::poll(std::int64_t now_ns) {
  if (!started_ || now_ns < next_deadline_ns_) return false;
  const std::int64_t skipped = (now_ns - next_deadline_ns_) / period_ns_;
  const std::uint64_t index = next_cycle_index_ + static_cast<std::uint64_t>(skipped);
  next_cycle_index_ = index + 1;
  if (skipped > 0) {
    // A whole period or more behind: skip the missed cycles rather than burst through
    // them, and re-anchor the schedule at now.
    stats_.slips += static_cast<std::uint64_t>(skipped);
    next_deadline_ns_ = now_ns + period_ns_;
    run_cycle(now_ns, index);
  } else {
    const std::int64_t deadline = next_deadline_ns_;
    next_deadline_ns_ = deadline + period_ns_;
    run_cycle(deadline, index);
  }
  return true;
}

bool Executive::tick(std::int64_t now_ns) {
  if (!started_) return false;
  const std::uint64_t index = next_cycle_index_;
  next_cycle_index_ = index + 1;
  next_deadline_ns_ = now_ns + period_ns_;
  run_cycle(now_ns, index);
  return true;
}

std::uint64_t Executive::run_for(std::uint64_t cycles) { return run_loop(cycles, nullptr); }

std::uint64_t Executive::run_until(const std::atomic<bool>& stop) {
  return run_loop(std::numeric_limits<std::uint64_t>::max(), &stop);
}

std::uint64_t Executive::run_loop(std::uint64_t cycles, const std::atomic<bool>* stop) {
  std::uint64_t done = 0;
  if (!started_) return done;
  while (done < cycles) {
    if (stop != nullptr && stop->load(std::memory_order_acquire)) break;
    if (poll(clock_.now_ns())) {
      ++done;
      continue;
    }
    const std::int64_t deadline = next_deadline_ns_;
    clock_.sleep_until(deadline);
    // A clock that cannot wait by itself (ExternalTickClock) would spin here forever.
    if (clock_.now_ns() < deadline) break;
  }
  return done;
}

void Executive::run_cycle(std::int64_t cycle_time_ns, std::uint64_t cycle_index) {
  cycle_time_ns_ = cycle_time_ns;
  cycle_index_ = cycle_index;
  const std::int64_t step_start_ns = timing_clock_.now_ns();
  std::int64_t mark_ns = step_start_ns;
  for (Task& task : tasks_) {
    if (cycle_index < task.next_due_cycle) continue;
    // The next turn is the next multiple of the divisor, so a task late after a slip
    // goes back to its usual phase instead of drifting.
    task.next_due_cycle = (cycle_index / task.divisor + 1) * task.divisor;
    task.fn();
    const std::int64_t end_ns = timing_clock_.now_ns();
    const std::int64_t run_ns = std::max<std::int64_t>(0, end_ns - mark_ns);
    mark_ns = end_ns;
    ++task.runs;
    if (run_ns > task.budget_ns) {
      ++task.overruns;
      ++stats_.task_overruns;
    }
    task.last_run_us = ceil_us(run_ns);
    task.max_run_us = std::max(task.max_run_us, task.last_run_us);
  }
  const std::int64_t step_ns = std::max<std::int64_t>(0, mark_ns - step_start_ns);
  ++stats_.cycles;
  if (step_ns > period_ns_) ++stats_.overrun_cycles;
  stats_.last_step_us = ceil_us(step_ns);
  stats_.max_step_us = std::max(stats_.max_step_us, stats_.last_step_us);
  stats_.last_load = static_cast<double>(step_ns) / static_cast<double>(period_ns_);
  stats_.max_load = std::max(stats_.max_load, stats_.last_load);
}

TaskStats Executive::task_stats(std::size_t index) const {
  const Task& task = tasks_[index];
  TaskStats stats;
  stats.name = task.name;
  stats.rate_hz = task.rate_hz;
  stats.budget_us = task.budget_us;
  stats.divisor = task.divisor;
  stats.runs = task.runs;
  stats.overruns = task.overruns;
  stats.last_run_us = task.last_run_us;
  stats.max_run_us = task.max_run_us;
  return stats;
}

}  // namespace cohort::runtime::exec
