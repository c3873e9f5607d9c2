#include "cohort/hw/hummer/brake.hpp"

#include "cohort/hw/hummer/stack_map.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::hw::hummer {

namespace {
constexpr FilterGains kBrakeGains{.kp = 200, .ki = 20, .kd = 800, .integration_limit = 600};
constexpr double kVelocityCountsS = 6000.0;      // released to down in 2/3 s
constexpr double kAccelerationCountsS2 = 40000.0;
constexpr std::uint16_t kStallErrorCounts = 600;  // 15% of the travel behind
}  // namespace

Brake::Brake(RegisterBus& bus) : Controller(bus, stack::kBrakePort, "brake") {}

bool Brake::initialize() {
  commanded_ = 0.0;
  return reset() && set_filter(kBrakeGains) && set_position_error_flag(kStallErrorCounts) && set_fraction(0.0);
}

bool Brake::set_fraction(double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  if (!move({.acceleration_counts_s2 = kAccelerationCountsS2,
             .velocity_counts_s = kVelocityCountsS,
             .position_counts = static_cast<std::int32_t>(std::lround(f * stack::kBrakeFullCounts))})) {
    return false;
  }
  commanded_ = f;
  return true;
}

bool Brake::read_fraction(double* fraction) {
  std::int32_t counts = 0;
  if (!read_real_position(&counts)) return false;
  *fraction = static_cast<double>(counts) / stack::kBrakeFullCounts;
  return true;
}

bool Brake::stalled(bool* stalled) {
  ChipStatus status;
  if (!read_status(&status)) return false;
  *stalled = status.position_error();
  return true;
}

}  // namespace cohort::hw::hummer
