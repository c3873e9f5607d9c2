// The fixed-rate executive and its clocks. Every test runs on an injected clock that the
// test steps by hand: nothing sleeps and nothing real is timed.

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "cohort/runtime/exec/executive.hpp"
#include "cohort/runtime/exec/external_tick_clock.hpp"
#include "cohort/runtime/exec/manual_clock.hpp"
#include "cohort/runtime/exec/steady_clock.hpp"

// Counts every allocation in this test binary, so a test can show that the executive's
// loop makes none. Replacing the global operator new is the standard's own hook for this.
// The replacements stay out of line so GCC does not pair the inlined free() with the
// operator new it came from and warn (-Wmismatched-new-delete).
namespace {
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* memory) noexcept { std::free(memory); }
[[gnu::noinline]] void operator delete(void* memory, std::size_t /*size*/) noexcept { std::free(memory); }

namespace {

using cohort::runtime::exec::Executive;
using cohort::runtime::exec::ExecutiveConfig;
using cohort::runtime::exec::ExternalTickClock;
using cohort::runtime::exec::ManualClock;
using cohort::runtime::exec::SteadyClock;
using cohort::runtime::exec::TaskFn;
using cohort::runtime::exec::TaskSpec;

constexpr std::int64_t kMs = 1'000'000;   // ns per ms
constexpr std::int64_t kPeriod = 100 * kMs;  // the 10 Hz base period, ns

ExecutiveConfig config_at(double rate_hz, std::size_t max_tasks = 16) {
  ExecutiveConfig config;
  config.rate_hz = rate_hz;
  config.max_tasks = max_tasks;
  return config;
}

// Records, for each call, the executive's cycle index and cycle time and the clock's time.
struct Recorder {
  const Executive* exec = nullptr;
  const cohort::runtime::exec::Clock* clock = nullptr;
  std::vector<std::uint64_t> indices;
  std::vector<std::int64_t> cycle_times_ns;
  std::vector<std::int64_t> clock_times_ns;
  void operator()() {
    indices.push_back(exec->cycle_index());
    cycle_times_ns.push_back(exec->cycle_time_ns());
    clock_times_ns.push_back(clock->now_ns());
  }
};

// Takes the next scripted time per call by advancing the manual clock (wraps around).
struct BusyTask {
  ManualClock* clock = nullptr;
  std::vector<std::int64_t> durations_ns;
  std::size_t calls = 0;
  void operator()() {
    clock->advance(durations_ns[calls % durations_ns.size()]);
    ++calls;
  }
};

struct Counter {
  std::uint64_t calls = 0;
  void operator()() { ++calls; }
  void bump() { calls += 10; }
};

std::string add_error(Executive& exec, const TaskSpec& spec) {
  std::string error;
  if (exec.add_task(spec, &error)) return "accepted";
  return error;
}

}  // namespace

TEST_CASE("a 10 Hz executive under a manual clock runs exactly N cycles in N periods") {
  const std::int64_t start_ns = 5'000 * kMs;
  ManualClock clock(start_ns);
  Executive exec(config_at(10.0), clock);
  REQUIRE(exec.period_ns() == kPeriod);
  Recorder recorder{&exec, &clock, {}, {}, {}};
  REQUIRE(exec.add_task({"step", 10.0, 1000, TaskFn::of(recorder)}));
  REQUIRE(exec.start());

  CHECK(exec.run_for(25) == 25);
  const auto stats = exec.stats();
  CHECK(stats.cycles == 25);
  CHECK(stats.slips == 0);
  CHECK(stats.overrun_cycles == 0);
  CHECK(exec.task_stats(0).runs == 25);
  // The first deadline is the start time; the loop returns right after the 25th cycle.
  CHECK(clock.now_ns() == start_ns + 24 * kPeriod);
  CHECK(exec.next_deadline_ns() == start_ns + 25 * kPeriod);
  REQUIRE(recorder.clock_times_ns.size() == 25);
  for (std::size_t k = 0; k < 25; ++k) {
    CHECK(recorder.clock_times_ns[k] == start_ns + static_cast<std::int64_t>(k) * kPeriod);
    CHECK(recorder.cycle_times_ns[k] == start_ns + static_cast<std::int64_t>(k) * kPeriod);
    CHECK(recorder.indices[k] == k);
  }

  // Stepping the clock by one period at a time: exactly one more cycle per period.
  for (int k = 0; k < 7; ++k) {
    clock.advance(kPeriod);
    CHECK(exec.poll(clock.now_ns()));
    CHECK_FALSE(exec.poll(clock.now_ns()));
  }
  CHECK(exec.stats().cycles == 32);
  CHECK(exec.stats().slips == 0);
}

TEST_CASE("poll runs a cycle exactly when the deadline is reached, not a nanosecond before") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  Counter counter;
  REQUIRE(exec.add_task({"count", 10.0, 1000, TaskFn::of(counter)}));
  CHECK_FALSE(exec.poll(0));  // not started
  REQUIRE(exec.start());
  CHECK(exec.next_deadline_ns() == 0);
  CHECK(exec.poll(0));
  CHECK_FALSE(exec.poll(0));
  CHECK_FALSE(exec.poll(kPeriod - 1));
  CHECK(exec.poll(kPeriod));
  CHECK_FALSE(exec.poll(kPeriod));
  CHECK(exec.next_deadline_ns() == 2 * kPeriod);
  CHECK(counter.calls == 2);
  CHECK(exec.stats().cycles == 2);
}

TEST_CASE("a 2 Hz task under a 10 Hz base runs every 5th cycle, tasks in table order") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  std::vector<char> order;
  std::vector<std::uint64_t> slow_indices;
  std::vector<std::uint64_t> slowest_indices;
  struct Mark {
    std::vector<char>* order;
    std::vector<std::uint64_t>* indices;
    const Executive* exec;
    char letter;
    void operator()() {
      order->push_back(letter);
      if (indices != nullptr) indices->push_back(exec->cycle_index());
    }
  };
  Mark fast{&order, nullptr, &exec, 'f'};
  Mark slow{&order, &slow_indices, &exec, 's'};
  Mark slowest{&order, &slowest_indices, &exec, 'z'};
  REQUIRE(exec.add_task({"slow", 2.0, 1000, TaskFn::of(slow)}));
  REQUIRE(exec.add_task({"fast", 10.0, 1000, TaskFn::of(fast)}));
  REQUIRE(exec.add_task({"slowest", 1.0, 1000, TaskFn::of(slowest)}));
  REQUIRE(exec.start());
  REQUIRE(exec.run_for(20) == 20);

  CHECK(exec.task_stats(0).divisor == 5);
  CHECK(exec.task_stats(1).divisor == 1);
  CHECK(exec.task_stats(2).divisor == 10);
  CHECK(slow_indices == std::vector<std::uint64_t>{0, 5, 10, 15});
  CHECK(slowest_indices == std::vector<std::uint64_t>{0, 10});
  CHECK(exec.task_stats(0).runs == 4);
  CHECK(exec.task_stats(1).runs == 20);
  CHECK(exec.task_stats(2).runs == 2);
  // Cycle 0 runs all three in table order; cycles 1..4 only the fast one.
  const std::vector<char> first_six{'s', 'f', 'z', 'f', 'f', 'f'};
  CHECK(std::vector<char>(order.begin(), order.begin() + 6) == first_six);
  CHECK(std::vector<char>(order.begin() + 6, order.begin() + 9) == std::vector<char>{'f', 's', 'f'});
}

TEST_CASE("a task whose fn takes longer than its budget is counted as an overrun") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  // Budget 20 ms: exactly the budget is fine, one nanosecond more is an overrun.
  BusyTask busy{&clock, {20 * kMs, 20 * kMs + 1, 5 * kMs, 30 * kMs, 0}, 0};
  REQUIRE(exec.add_task({"busy", 10.0, 20'000, TaskFn::of(busy)}));
  REQUIRE(exec.start());

  std::vector<std::int64_t> last_us;
  std::vector<std::uint64_t> overruns;
  for (int k = 0; k < 5; ++k) {
    REQUIRE(exec.run_for(1) == 1);
    last_us.push_back(exec.task_stats(0).last_run_us);
    overruns.push_back(exec.task_stats(0).overruns);
  }
  // Run times are rounded up to whole us, so 20 ms + 1 ns reads 20001 us.
  CHECK(last_us == std::vector<std::int64_t>{20'000, 20'001, 5'000, 30'000, 0});
  CHECK(overruns == std::vector<std::uint64_t>{0, 1, 1, 2, 2});
  const auto task = exec.task_stats(0);
  CHECK(task.name == "busy");
  CHECK(task.runs == 5);
  CHECK(task.overruns == 2);
  CHECK(task.max_run_us == 30'000);
  CHECK(task.budget_us == 20'000);
  const auto stats = exec.stats();
  CHECK(stats.task_overruns == 2);
  CHECK(stats.overrun_cycles == 0);  // 30 ms is well inside the 100 ms period
  CHECK(stats.slips == 0);
  CHECK(stats.max_step_us == 30'000);
  CHECK(stats.last_step_us == 0);
  CHECK(stats.max_load == 0.3);
  CHECK(stats.last_load == 0.0);
}

TEST_CASE("a cycle longer than the period is an overrun cycle, with its load, but no slip") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  // Cycle 0: 60 + 60 ms = 120 ms (overrun); cycle 1: 30 + 20 ms; cycle 2: exactly 100 ms;
  // cycle 3: 100 ms + 1 ns.
  BusyTask first{&clock, {60 * kMs, 30 * kMs, 50 * kMs, 50 * kMs}, 0};
  BusyTask second{&clock, {60 * kMs, 20 * kMs, 50 * kMs, 50 * kMs + 1}, 0};
  REQUIRE(exec.add_task({"first", 10.0, 100'000, TaskFn::of(first)}));
  REQUIRE(exec.add_task({"second", 10.0, 100'000, TaskFn::of(second)}));
  REQUIRE(exec.start());

  REQUIRE(exec.run_for(1) == 1);
  auto stats = exec.stats();
  CHECK(stats.overrun_cycles == 1);
  CHECK(stats.last_step_us == 120'000);
  CHECK(stats.last_load == 1.2);
  CHECK(clock.now_ns() == 120 * kMs);
  // 20 ms late for the 100 ms deadline, less than a period: the cycle keeps the schedule.
  REQUIRE(exec.run_for(1) == 1);
  stats = exec.stats();
  CHECK(exec.cycle_time_ns() == kPeriod);
  CHECK(exec.next_deadline_ns() == 2 * kPeriod);
  CHECK(stats.slips == 0);
  CHECK(stats.overrun_cycles == 1);
  CHECK(stats.last_step_us == 50'000);
  CHECK(stats.last_load == 0.5);
  CHECK(stats.max_load == 1.2);
  CHECK(stats.max_step_us == 120'000);

  REQUIRE(exec.run_for(1) == 1);
  CHECK(exec.stats().last_load == 1.0);
  CHECK(exec.stats().overrun_cycles == 1);  // exactly the period is not an overrun
  REQUIRE(exec.run_for(1) == 1);
  CHECK(exec.stats().overrun_cycles == 2);
  CHECK(exec.stats().last_step_us == 100'001);
  CHECK(exec.stats().cycles == 4);
  CHECK(exec.stats().task_overruns == 0);  // each task stayed inside its 100 ms budget
}

TEST_CASE("a clock jump of 3.5 periods counts exactly 3 slips and runs no burst") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  Recorder recorder{&exec, &clock, {}, {}, {}};
  REQUIRE(exec.add_task({"step", 10.0, 1000, TaskFn::of(recorder)}));
  REQUIRE(exec.start());
  REQUIRE(exec.poll(clock.now_ns()));

  // The clock reaches the next deadline (100 ms) and then jumps 3.5 periods.
  clock.set(kPeriod + 3 * kPeriod + kPeriod / 2);
  CHECK(exec.poll(clock.now_ns()));
  CHECK(exec.stats().slips == 3);
  CHECK(exec.stats().cycles == 2);
  CHECK(exec.cycle_index() == 4);  // cycles 1, 2 and 3 were skipped
  CHECK(exec.cycle_time_ns() == 450 * kMs);
  // Re-anchored at now: nothing more is due until a full period later.
  CHECK(exec.next_deadline_ns() == 550 * kMs);
  CHECK_FALSE(exec.poll(clock.now_ns()));
  CHECK_FALSE(exec.poll(550 * kMs - 1));

  REQUIRE(exec.run_for(3) == 3);
  CHECK(recorder.clock_times_ns ==
        std::vector<std::int64_t>{0, 450 * kMs, 550 * kMs, 650 * kMs, 750 * kMs});
  CHECK(recorder.indices == std::vector<std::uint64_t>{0, 4, 5, 6, 7});
  CHECK(exec.stats().slips == 3);
  CHECK(exec.stats().cycles == 5);
}

TEST_CASE("lateness under one period keeps the schedule, a whole period late is one slip") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  Counter counter;
  REQUIRE(exec.add_task({"count", 10.0, 1000, TaskFn::of(counter)}));
  REQUIRE(exec.start());
  REQUIRE(exec.poll(0));

  // Deadline 100 ms, polled at 200 ms - 1 ns: on schedule, late by just under a period.
  CHECK(exec.poll(2 * kPeriod - 1));
  CHECK(exec.stats().slips == 0);
  CHECK(exec.cycle_time_ns() == kPeriod);
  CHECK(exec.next_deadline_ns() == 2 * kPeriod);

  // Deadline 200 ms, polled at 300 ms: the 200 ms cycle is skipped, one runs at 300 ms.
  CHECK(exec.poll(3 * kPeriod));
  CHECK(exec.stats().slips == 1);
  CHECK(exec.cycle_time_ns() == 3 * kPeriod);
  CHECK(exec.next_deadline_ns() == 4 * kPeriod);
  CHECK(exec.cycle_index() == 3);
  CHECK(counter.calls == 3);
}

TEST_CASE("a task whose turn falls in skipped cycles runs once next cycle, then keeps its phase") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  Recorder slow{&exec, &clock, {}, {}, {}};
  Counter fast;
  REQUIRE(exec.add_task({"slow", 2.0, 1000, TaskFn::of(slow)}));
  REQUIRE(exec.add_task({"fast", 10.0, 1000, TaskFn::of(fast)}));
  REQUIRE(exec.start());
  REQUIRE(exec.run_for(4) == 4);  // cycles 0..3 at 0..300 ms; next deadline 400 ms
  // 2.5 periods past the 400 ms deadline: cycles 4 and 5 are skipped, cycle 6 runs.
  clock.set(4 * kPeriod + 2 * kPeriod + kPeriod / 2);
  REQUIRE(exec.run_for(5) == 5);  // cycles 6..10
  CHECK(exec.stats().slips == 2);
  CHECK(slow.indices == std::vector<std::uint64_t>{0, 6, 10});
  CHECK(slow.clock_times_ns == std::vector<std::int64_t>{0, 650 * kMs, 1050 * kMs});
  CHECK(fast.calls == 9);
}

TEST_CASE("each tick drives exactly one cycle, whatever the time between ticks") {
  ExternalTickClock clock;
  Executive exec(config_at(10.0), clock);
  Recorder every{&exec, &clock, {}, {}, {}};
  Counter slow;
  REQUIRE(exec.add_task({"every", 10.0, 1000, TaskFn::of(every)}));
  REQUIRE(exec.add_task({"slow", 2.0, 1000, TaskFn::of(slow)}));
  CHECK_FALSE(exec.tick(0));  // not started
  REQUIRE(exec.start());

  // Ticks 1 ns apart, 10 periods apart, or at a repeated time: one cycle each, no slips.
  const std::vector<std::int64_t> ticks{0, 1, kPeriod, 11 * kPeriod, 11 * kPeriod,
                                        12 * kPeriod, 13 * kPeriod, 14 * kPeriod,
                                        15 * kPeriod, 16 * kPeriod};
  for (const std::int64_t t : ticks) {
    REQUIRE(clock.on_tick(t));
    CHECK(exec.tick(clock.now_ns()));
  }
  CHECK(clock.ticks() == 10);
  CHECK(exec.stats().cycles == 10);
  CHECK(exec.stats().slips == 0);
  CHECK(every.cycle_times_ns == ticks);
  CHECK(every.indices == std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
  CHECK(slow.calls == 2);  // ticks 0 and 5
  CHECK(exec.next_deadline_ns() == 17 * kPeriod);
  // Time on the sim clock does not pass inside a tick, so the measured step is zero.
  CHECK(exec.stats().max_step_us == 0);
}

TEST_CASE("lockstep ticks can be timed on a separate clock to count real overruns") {
  ExternalTickClock sim_clock;
  ManualClock cpu_clock;
  Executive exec(config_at(10.0), sim_clock, cpu_clock);
  BusyTask busy{&cpu_clock, {30 * kMs, 10 * kMs}, 0};
  REQUIRE(exec.add_task({"busy", 10.0, 20'000, TaskFn::of(busy)}));
  REQUIRE(exec.start());
  REQUIRE(sim_clock.on_tick(kPeriod));
  REQUIRE(exec.tick(sim_clock.now_ns()));
  REQUIRE(sim_clock.on_tick(2 * kPeriod));
  REQUIRE(exec.tick(sim_clock.now_ns()));
  CHECK(exec.task_stats(0).overruns == 1);
  CHECK(exec.task_stats(0).max_run_us == 30'000);
  CHECK(exec.task_stats(0).last_run_us == 10'000);
  CHECK(exec.stats().max_load == 0.3);
  CHECK(exec.stats().last_load == 0.1);
  CHECK(exec.cycle_time_ns() == 2 * kPeriod);
}

TEST_CASE("run_for returns instead of spinning on a clock that cannot wait by itself") {
  ExternalTickClock clock(7 * kMs);
  Executive exec(config_at(10.0), clock);
  Counter counter;
  REQUIRE(exec.add_task({"count", 10.0, 1000, TaskFn::of(counter)}));
  REQUIRE(exec.start());
  // The first deadline (7 ms) is due, the next is not, and the clock will not move.
  CHECK(exec.run_for(5) == 1);
  CHECK(counter.calls == 1);
  CHECK(clock.now_ns() == 7 * kMs);
}

TEST_CASE("run_until stops when the flag is raised, and the loops do nothing before start") {
  ManualClock clock;
  Executive exec(config_at(50.0), clock);
  std::atomic<bool> stop{false};
  struct StopAfter {
    std::atomic<bool>* stop;
    std::uint64_t calls = 0;
    void operator()() {
      if (++calls == 7) stop->store(true);
    }
  };
  StopAfter task{&stop};
  REQUIRE(exec.add_task({"stopper", 50.0, 1000, TaskFn::of(task)}));
  CHECK(exec.run_for(3) == 0);
  CHECK(exec.run_until(stop) == 0);
  REQUIRE(exec.start());
  CHECK(exec.run_until(stop) == 7);
  CHECK(clock.now_ns() == 6 * 20 * kMs);
  CHECK(exec.run_until(stop) == 0);  // already raised
}

TEST_CASE("invalid executive configurations are refused with the parameter and its value") {
  struct Case {
    ExecutiveConfig config;
    std::string message;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases{
      {config_at(0.0), "executive.rate_hz = 0: must be > 0"},
      {config_at(-10.0), "executive.rate_hz = -10: must be > 0"},
      {config_at(nan), "executive.rate_hz = nan: must be finite"},
      {config_at(inf), "executive.rate_hz = inf: must be finite"},
      {config_at(-inf), "executive.rate_hz = -inf: must be finite"},
      {config_at(1'000'001.0), "executive.rate_hz = 1000001: must be at most 1000000"},
      {config_at(10.0, 0), "executive.max_tasks = 0: must be at least 1"},
      {config_at(10.0, 1025), "executive.max_tasks = 1025: must be at most 1024"},
  };
  ManualClock clock;
  for (const Case& c : cases) {
    std::string error;
    CHECK_FALSE(validate(c.config, &error));
    CHECK(error == c.message);
    CHECK_FALSE(validate(c.config, nullptr));

    Executive exec(c.config, clock);
    CHECK_FALSE(exec.valid());
    CHECK(exec.config_error() == c.message);
    Counter counter;
    std::string add;
    CHECK_FALSE(exec.add_task({"t", 1.0, 1000, TaskFn::of(counter)}, &add));
    CHECK(add == c.message);
    std::string start;
    CHECK_FALSE(exec.start(&start));
    CHECK(start == c.message);
    CHECK_FALSE(exec.poll(0));
    CHECK_FALSE(exec.tick(0));
  }

  // The edges that are allowed.
  std::string error = "untouched";
  CHECK(validate(config_at(1'000'000.0), &error));
  CHECK(validate(config_at(1e-3), &error));
  CHECK(validate(config_at(10.0, 1), &error));
  CHECK(validate(config_at(10.0, 1024), &error));
  CHECK(error == "untouched");
  CHECK(Executive(config_at(1'000'000.0), clock).period_ns() == 1000);
  CHECK(Executive(config_at(3.0), clock).period_ns() == 333'333'333);
}

TEST_CASE("tasks are refused with the task, the parameter and its value") {
  ManualClock clock;
  Executive exec(config_at(10.0, 3), clock);
  Counter counter;
  const TaskFn fn = TaskFn::of(counter);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  CHECK(add_error(exec, {"nav", 3.0, 1000, fn}) ==
        "task \"nav\".rate_hz = 3: must divide executive.rate_hz = 10 evenly");
  CHECK(add_error(exec, {"nav", 20.0, 1000, fn}) ==
        "task \"nav\".rate_hz = 20: must be at most executive.rate_hz = 10");
  CHECK(add_error(exec, {"nav", 10.000001, 1000, fn}) ==
        "task \"nav\".rate_hz = 10.000001: must be at most executive.rate_hz = 10");
  CHECK(add_error(exec, {"nav", 0.0, 1000, fn}) == "task \"nav\".rate_hz = 0: must be > 0");
  CHECK(add_error(exec, {"nav", -2.0, 1000, fn}) == "task \"nav\".rate_hz = -2: must be > 0");
  CHECK(add_error(exec, {"nav", nan, 1000, fn}) == "task \"nav\".rate_hz = nan: must be finite");
  CHECK(add_error(exec, {"nav", 1e-9, 1000, fn}) ==
        "task \"nav\".rate_hz = 0.000000001: must be at least 0.00000001 "
        "(executive.rate_hz = 10 / 1000000000)");
  CHECK(add_error(exec, {"nav", 2.0, 0, fn}) == "task \"nav\".budget_us = 0: must be > 0");
  CHECK(add_error(exec, {"nav", 2.0, -5, fn}) == "task \"nav\".budget_us = -5: must be > 0");
  CHECK(add_error(exec, {"nav", 2.0, 100'001, fn}) ==
        "task \"nav\".budget_us = 100001: must be at most the executive period (100000 us)");
  CHECK(add_error(exec, {"nav", 2.0, 1000, TaskFn()}) == "task \"nav\".fn: must not be empty");
  CHECK(add_error(exec, {"", 2.0, 1000, fn}) == "task.name = \"\": must not be empty");
  CHECK(exec.task_count() == 0);

  CHECK(add_error(exec, {"nav", 2.0, 100'000, fn}) == "accepted");
  CHECK(add_error(exec, {"nav", 5.0, 1000, fn}) ==
        "task \"nav\": a task of this name is already in the table");
  CHECK(add_error(exec, {"log", 1.0, 1000, fn}) == "accepted");
  CHECK(add_error(exec, {"slow", 0.1, 1000, fn}) == "accepted");
  CHECK(add_error(exec, {"extra", 1.0, 1000, fn}) ==
        "task \"extra\": the task table is full (executive.max_tasks = 3)");
  CHECK_FALSE(exec.add_task({"extra", 1.0, 1000, fn}));  // a null error pointer is fine
  CHECK(exec.task_count() == 3);
  CHECK(exec.task_stats(0).divisor == 5);
  CHECK(exec.task_stats(1).divisor == 10);
  CHECK(exec.task_stats(2).divisor == 100);

  // Every whole divisor is accepted, including ones not exact in binary (10 / 0.1).
  Executive wide(config_at(10.0, 8), clock);
  const std::vector<double> rates{10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1, 1e-8};
  const std::vector<std::uint64_t> divisors{1, 2, 5, 10, 20, 50, 100, 1'000'000'000};
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const std::string name = "t" + std::to_string(i);
    REQUIRE(add_error(wide, {name, rates[i], 1000, fn}) == "accepted");
    CHECK(wide.task_stats(i).divisor == divisors[i]);
  }
}

TEST_CASE("adding a task after start is refused, as are a second start and an empty table") {
  ManualClock clock;
  Executive exec(config_at(10.0), clock);
  std::string error;
  CHECK_FALSE(exec.start(&error));
  CHECK(error == "executive: the task table is empty; add_task before start()");
  CHECK_FALSE(exec.started());

  Counter counter;
  REQUIRE(exec.add_task({"step", 10.0, 1000, TaskFn::of(counter)}));
  REQUIRE(exec.start(&error));
  CHECK(exec.started());
  CHECK(add_error(exec, {"late", 10.0, 1000, TaskFn::of(counter)}) ==
        "task \"late\": tasks cannot be added after start()");
  CHECK(exec.task_count() == 1);
  CHECK_FALSE(exec.start(&error));
  CHECK(error == "executive: already started");
  CHECK(exec.run_for(3) == 3);
  CHECK(counter.calls == 3);
}

TEST_CASE("the run loop and lockstep ticks allocate nothing") {
  ManualClock clock;
  Executive exec(config_at(100.0, 4), clock);
  BusyTask busy{&clock, {1 * kMs, 3 * kMs, 12 * kMs}, 0};  // includes overruns
  Counter counter;
  Counter slow;
  REQUIRE(exec.add_task({"busy", 100.0, 2'000, TaskFn::of(busy)}));
  REQUIRE(exec.add_task({"count", 50.0, 1'000, TaskFn::member<&Counter::bump>(counter)}));
  REQUIRE(exec.add_task({"slow", 1.0, 1'000, TaskFn::of(slow)}));
  REQUIRE(exec.start());

  const std::uint64_t before = g_allocations.load();
  const std::uint64_t ran = exec.run_for(1000);
  std::uint64_t polls_run = 0;
  for (int k = 0; k < 1000; ++k) {
    clock.advance(35 * kMs);  // 3.5 periods: every poll slips
    if (exec.poll(clock.now_ns())) ++polls_run;
  }
  std::uint64_t ticks_run = 0;
  for (int k = 0; k < 1000; ++k)
    if (exec.tick(clock.now_ns() + k)) ++ticks_run;
  const auto stats = exec.stats();
  const auto task = exec.task_stats(0);
  const std::uint64_t after = g_allocations.load();

  CHECK(after - before == 0);
  CHECK(ran == 1000);
  CHECK(polls_run == 1000);
  CHECK(ticks_run == 1000);
  CHECK(stats.cycles == 3000);
  CHECK(task.runs == 3000);
  CHECK(stats.slips > 0);
  CHECK(stats.overrun_cycles > 0);
  // The counter proves the hook works: a vector allocates and is counted.
  const std::uint64_t probe = g_allocations.load();
  std::vector<int> allocating(16);
  CHECK(g_allocations.load() - probe >= 1);
}

TEST_CASE("a TaskFn calls a function with its context, a functor, or a member") {
  struct Context {
    int value = 0;
  };
  Context context;
  const TaskFn plain([](void* c) { static_cast<Context*>(c)->value += 3; }, &context);
  CHECK_FALSE(plain.empty());
  plain();
  plain();
  CHECK(context.value == 6);

  Counter counter;
  TaskFn::of(counter)();
  TaskFn::member<&Counter::bump>(counter)();
  CHECK(counter.calls == 11);

  int hits = 0;
  const auto lambda = [&hits] { ++hits; };  // a const object is fine too
  const TaskFn from_lambda = TaskFn::of(lambda);
  from_lambda();
  CHECK(hits == 1);
  CHECK(TaskFn().empty());
}

TEST_CASE("a manual clock only moves forward, and sleep_until jumps to the deadline") {
  ManualClock clock(10);
  CHECK(clock.now_ns() == 10);
  CHECK(clock.advance(5));
  CHECK(clock.now_ns() == 15);
  CHECK_FALSE(clock.advance(-1));
  CHECK(clock.now_ns() == 15);
  CHECK(clock.advance(0));
  CHECK(clock.now_ns() == 15);
  CHECK_FALSE(clock.set(14));
  CHECK(clock.set(15));
  CHECK(clock.set(100));
  CHECK(clock.now_ns() == 100);
  clock.sleep_until(50);  // already past: unchanged
  CHECK(clock.now_ns() == 100);
  clock.sleep_until(250);
  CHECK(clock.now_ns() == 250);
}

TEST_CASE("an external tick clock holds the latest tick and never goes back") {
  ExternalTickClock clock(5);
  CHECK(clock.now_ns() == 5);
  CHECK(clock.ticks() == 0);
  CHECK(clock.on_tick(5));
  CHECK(clock.on_tick(40));
  CHECK_FALSE(clock.on_tick(39));
  CHECK(clock.now_ns() == 40);
  CHECK(clock.ticks() == 2);
  clock.sleep_until(1'000);  // does not block and does not move time
  CHECK(clock.now_ns() == 40);
  CHECK_FALSE(clock.on_tick(4));
  CHECK(clock.ticks() == 2);
}

TEST_CASE("the steady clock never goes backwards and a past deadline returns at once") {
  SteadyClock clock;
  const std::int64_t first = clock.now_ns();
  const std::int64_t second = clock.now_ns();
  CHECK(second >= first);
  clock.sleep_until(first);  // already passed: no real sleep
  CHECK(clock.now_ns() >= first);
}
