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

bool Steer::can_turn() const {
  const double min_mps = kMinSpeedMph * stack::kMpsPerMph;
  return speed_.mps() >= min_mps && speed_.last_cycle_mps() >= min_mps;
}

bool Steer::hold() {
  ChipStatus status;
  if (!read_status(&status)) return false;
  if (status.trajectory_complete()) return true;
  std::int32_t desired = 0;
  if (!stop_abruptly() || !read_desired_position(&desired)) return false;
  commanded_deg_ = (desired - zero_counts_) / stack::kSteerCountsPerDeg;
  return true;
}

bool Steer::set_angle(double angle_deg, double velocity_deg_s, double acceleration_deg_s2) {
  if (!can_turn()) {
    char text[96];
    std::snprintf(text, sizeof text, "not turned below %.0f mph (at %.1f mph)", kMinSpeedMph,
                  std::min(speed_.mps(), speed_.last_cycle_mps()) / stack::kMpsPerMph);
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
