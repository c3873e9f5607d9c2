#include "cohort/runtime/exec/manual_clock.hpp"

namespace cohort::runtime::exec {

void ManualClock::sleep_until(std::int64_t deadline_ns) {
  if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
}

bool ManualClock::advance(std::int64_t delta_ns) {
  if (delta_ns < 0) return false;
  now_ns_ += delta_ns;
  return true;
}

bool ManualClock::set(std::int64_t time_ns) {
  if (time_ns < now_ns_) return false;
  now_ns_ = time_ns;
  return true;
}

}  // namespace cohort::runtime::exec
