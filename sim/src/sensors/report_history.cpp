#include "cohort/sim/sensors/report_history.hpp"

#include <algorithm>

namespace cohort::sim {

void ReportHistory::reset(std::size_t robots, std::size_t capacity) {
  robots_ = robots;
  capacity_ = std::max<std::size_t>(capacity, 1);
  records_ = 0;
  times_.assign(capacity_, 0.0);
  ticks_.assign(capacity_, 0);
  samples_.assign(capacity_ * robots_, ReportSample{});
}

void ReportHistory::begin_record(double time_s, std::uint64_t tick) {
  if (capacity_ == 0) return;
  ++records_;
  const std::size_t col = column(0);
  times_[col] = time_s;
  ticks_[col] = tick;
  auto first = samples_.begin() + static_cast<std::ptrdiff_t>(col * robots_);
  std::fill(first, first + static_cast<std::ptrdiff_t>(robots_), ReportSample{});
}

void ReportHistory::set(std::size_t robot, const runtime::Vec2& position_m, double heading_rad, double speed_mps) {
  ReportSample& s = samples_[column(0) * robots_ + robot];
  s.position_m = position_m;
  s.heading_rad = heading_rad;
  s.speed_mps = speed_mps;
  s.present = true;
}

}  // namespace cohort::sim
