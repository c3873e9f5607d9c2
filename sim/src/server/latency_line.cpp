#include "cohort/sim/server/latency_line.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::sim {

LatencyLine::LatencyLine(double latency_s, double jitter_s, double tick_s, std::uint64_t seed)
    : latency_s_(latency_s),
      jitter_s_(jitter_s),
      tick_s_(tick_s),
      max_ticks_(static_cast<std::uint64_t>(std::llround((latency_s + jitter_s) / tick_s))),
      rng_(seed) {}

std::uint64_t LatencyLine::draw_ticks() {
  const double delay_s = jitter_s_ > 0.0 ? latency_s_ + rng_.uniform(-jitter_s_, jitter_s_) : latency_s_;
  return static_cast<std::uint64_t>(std::llround(std::max(0.0, delay_s) / tick_s_));
}

void LatencyLine::hold_command(std::uint64_t tick, const runtime::Command& command) {
  const std::uint64_t due = tick + draw_ticks();
  // In order of the tick they are due; one due with another keeps the answer's order.
  const auto at = std::upper_bound(held_.begin(), held_.end(), due,
                                   [](std::uint64_t t, const auto& held) { return t < held.first; });
  held_.insert(at, {due, command});
}

bool LatencyLine::due_command(std::uint64_t tick, runtime::Command* out) {
  bool any = false;
  while (!held_.empty() && held_.front().first <= tick) {
    *out = std::move(held_.front().second);
    held_.pop_front();
    any = true;
  }
  return any;
}

}  // namespace cohort::sim
