#include "cohort/runtime/exec/steady_clock.hpp"

#include <chrono>
#include <thread>

namespace cohort::runtime::exec {

std::int64_t SteadyClock::now_ns() const {
  const auto since_epoch = std::chrono::steady_clock::now().time_since_epoch();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count();
}

void SteadyClock::sleep_until(std::int64_t deadline_ns) {
  const std::chrono::steady_clock::time_point deadline(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::nanoseconds(deadline_ns)));
  // sleep_until may wake early on a signal; loop until the deadline has really passed.
  while (now_ns() < deadline_ns) std::this_thread::sleep_until(deadline);
}

}  // namespace cohort::runtime::exec
