#include "cohort/hw/hummer/steer.hpp"

#include "cohort/hw/hummer/speed.hpp"
#include "cohort/hw/hummer/stack_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cohort::hw::hummer {

namespace {
constexpr FilterGains kSteerGains{.kp = 300, .ki = 10, .kd = 1200, .integration_limit = 400};
constexpr std::uint16_t kStallErrorCounts = 800;  // 8 degrees behind
}  // namespace

Steer::Steer(RegisterBus& bus, const Speed& speed) : Controller(bus, stack::kSteerPort, "steer"), speed_(speed) {}

bool Steer::initialize() {
  commanded_deg_ = 0.0;
  return reset() && set_filter(kSteerGains) && set_position_error_flag(kStallErrorCounts) &&
         read_real_position(&zero_counts_);
}

bool Steer::can_turn() const { return speed_.mph() >= kMinSpeedMph; }

bool Steer::set_angle(double angle_deg, double velocity_deg_s, double acceleration_deg_s2) {
  if (!can_turn()) {
    char text[96];
    std::snprintf(text, sizeof text, "not turned below %.0f mph (at %.1f mph)", kMinSpeedMph, speed_.mph());
    return fail(text);
  }
  const double a = std::clamp(angle_deg, -stack::kSteerMaxDeg, stack::kSteerMaxDeg);
  if (!move({.acceleration_counts_s2 = std::fabs(acceleration_deg_s2) * stack::kSteerCountsPerDeg,
             .velocity_counts_s = std::fabs(velocity_deg_s) * stack::kSteerCountsPerDeg,
             .position_counts = zero_counts_ + static_cast<std::int32_t>(std::lround(a * stack::kSteerCountsPerDeg))})) {
    return false;
  }
  commanded_deg_ = a;
  return true;
}

bool Steer::read_angle(double* angle_deg) {
  std::int32_t counts = 0;
  if (!read_real_position(&counts)) return false;
  *angle_deg = (counts - zero_counts_) / stack::kSteerCountsPerDeg;
  return true;
}

}  // namespace cohort::hw::hummer
