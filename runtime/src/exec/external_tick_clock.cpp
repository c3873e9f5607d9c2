#include "cohort/runtime/exec/external_tick_clock.hpp"

namespace cohort::runtime::exec {

std::int64_t ExternalTickClock::now_ns() const { return now_ns_.load(std::memory_order_acquire); }

void ExternalTickClock::sleep_until(std::int64_t /*deadline_ns*/) {
  // Never blocks: in lockstep the simulator's ticks drive the executive (Executive::tick).
}

bool ExternalTickClock::on_tick(std::int64_t sim_time_ns) {
  std::int64_t latest = now_ns_.load(std::memory_order_relaxed);
  // Compare-and-swap so a late, older tick from another thread cannot move time back.
  do {
    if (sim_time_ns < latest) return false;
  } while (!now_ns_.compare_exchange_weak(latest, sim_time_ns, std::memory_order_acq_rel,
                                          std::memory_order_relaxed));
  ticks_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

std::uint64_t ExternalTickClock::ticks() const { return ticks_.load(std::memory_order_relaxed); }

}  // namespace cohort::runtime::exec
