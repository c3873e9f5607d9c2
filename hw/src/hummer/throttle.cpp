#include "cohort/hw/hummer/throttle.hpp"

#include "cohort/hw/hummer/lm629.hpp"
#include "cohort/hw/hummer/stack_map.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::hw::hummer {

namespace {
// Proportional gain only, at its most: one count of error saturates the drive.
constexpr FilterGains kThrottleGains{.kp = lm629::kMaxWord, .ki = 0, .kd = 0, .integration_limit = 0};
constexpr std::uint16_t kPulseErrorCounts = lm629::kMaxWord;
constexpr double kCloseMarginS = 0.2;
}  // namespace

Throttle::Throttle(RegisterBus& bus) : Controller(bus, stack::kThrottlePort, "throttle") {}

bool Throttle::initialize() {
  estimate_at_start_ = 0.0;
  pulse_start_s_ = pulse_end_s_ = 0.0;
  direction_ = 0.0;
  return reset() && set_filter(kThrottleGains) && set_position_error_stop(kPulseErrorCounts);
}

double Throttle::estimate(double time_s) const {
  const double ran = std::clamp(time_s, pulse_start_s_, pulse_end_s_) - pulse_start_s_;
  return std::clamp(estimate_at_start_ + direction_ * ran / stack::kThrottleFullTravelS, 0.0, 1.0);
}

bool Throttle::pulse(double time_s, double duration_s, bool open) {
  const double d = std::clamp(duration_s, lm629::kSamplePeriodS, kMaxPulseS);
  const double now = estimate(time_s);
  // The motor is off after a pulse; turn it off now if one still runs, so that the
  // next starts from no error.
  if (pulsing(time_s) && !motor_off()) return false;
  estimate_at_start_ = now;
  pulse_start_s_ = pulse_end_s_ = time_s;
  direction_ = 0.0;
  if (!clear_status(0x7E)) return false;
  // The desired position runs at kPulseErrorCounts / d: the error passes LPES's limit
  // after d, and the chip turns the motor off.
  if (!move({.velocity_mode = true,
             .forward = open,
             .acceleration_counts_s2 = 1e12,  // the chip's largest: at the velocity from the first sample
             .velocity_counts_s = kPulseErrorCounts / d})) {
    return false;
  }
  pulse_end_s_ = time_s + d;
  direction_ = open ? 1.0 : -1.0;
  return true;
}

bool Throttle::close(double time_s) {
  // Run to its end, the pulse leaves the servo against its stop and the estimate at 0
  // (the margin is clamped off); cut short by the next pulse, the estimate is where the
  // servo got to.
  const double needed = estimate(time_s) * stack::kThrottleFullTravelS + kCloseMarginS;
  return pulse(time_s, std::min(needed, kMaxPulseS), false);
}

void Throttle::correct(double time_s, double fraction) {
  estimate_at_start_ = std::clamp(fraction, 0.0, 1.0);
  pulse_start_s_ = pulse_end_s_ = time_s;
  direction_ = 0.0;
}

bool Throttle::move_toward(double time_s, double fraction, double max_duration_s) {
  const double delta = std::clamp(fraction, 0.0, 1.0) - estimate(time_s);
  if (std::fabs(delta) < 0.005) return true;
  return pulse(time_s, std::min(std::fabs(delta) * stack::kThrottleFullTravelS, max_duration_s), delta > 0);
}

}  // namespace cohort::hw::hummer
