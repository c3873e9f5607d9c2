#include "cohort/hw/hummer/hummer_body.hpp"

#include "cohort/hw/hummer/stack_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cohort::hw::hummer {

namespace {
constexpr double kSteerDeadbandDeg = 0.25;  // closer than this, the wheel is not moved again
// The belt: checked over windows of a second in which the vehicle goes at least this
// fast with the wheels at least this far over; two windows in a row turning less than
// kBeltRatio of what the wheels' angle gives is a slipping belt.
constexpr double kBeltMinSpeedMps = 1.5;
constexpr double kBeltMinWheelDeg = 4.0;
constexpr double kBeltMinTurnRad = 0.1;
constexpr double kBeltRatio = 0.7;
constexpr int kBeltWindows = 2;
// The throttle: at the first cycle with no pulse running after pulses that moved the
// estimate at least kThrottleMinAsked since the last such cycle, the TPI having moved
// less than kThrottleRatio of that is a miss; kThrottleMisses of them in a row are a
// fault (stuck, or the clutch out). Then the estimate is corrected to the TPI: over a
// slow bus the pulses' timing drifts it (a loaded host's latency cuts pulses short,
// hence the large moves and the misses in a row).
constexpr double kThrottleMinAsked = 0.25;
constexpr double kThrottleRatio = 0.4;
constexpr int kThrottleMisses = 2;
// The brake: its potentiometer this far from its encoder for this many cycles in a row.
constexpr double kBrakeOffFraction = 0.15;
constexpr int kBrakeOffCycles = 5;

double sensor_fraction(double volts) {
  return (volts - stack::kPositionSensorZeroV) / stack::kPositionSensorSpanV;
}
}  // namespace

HummerBody::HummerBody(std::unique_ptr<HummerStack> stack, const HummerBodyConfig& config)
    : stack_(std::move(stack)), config_(config) {}

std::unique_ptr<HummerBody> HummerBody::create(std::unique_ptr<HummerStack> stack, const HummerBodyConfig& config,
                                               std::string* error) {
  std::unique_ptr<HummerBody> body(new HummerBody(std::move(stack), config));
  double heading = 0.0;
  if (!body->read_heading(&heading) || !body->stack_->counter.read_pulses(&body->last_pulses_)) {
    if (error) *error = body->stack_->counter.error();
    return nullptr;
  }
  body->pose_.position_m = config.start_position_m;
  body->pose_.heading_rad = config.start_heading_given ? config.start_heading_rad : heading;
  body->last_heading_rad_ = heading;
  body->heading_offset_rad_ = body->pose_.heading_rad - heading;
  return body;
}

bool HummerBody::read_heading(double* heading_rad) {
  double compass_deg = 0.0;
  if (!stack_->counter.read_compass_deg(&compass_deg)) return false;
  *heading_rad = runtime::wrap_angle(runtime::kPi / 2.0 - runtime::deg_to_rad(compass_deg));
  return true;
}

void HummerBody::fault(const std::string& why) {
  std::lock_guard<std::mutex> lock(fault_mutex_);
  if (fault_.empty()) fault_ = "hummer: " + why;
}

bool HummerBody::faulted(std::string* why) const {
  std::lock_guard<std::mutex> lock(fault_mutex_);
  if (why) *why = fault_;
  return !fault_.empty();
}

void HummerBody::check_belt(double time_s, double heading_rad, double wheel_deg) {
  const double dt = last_time_s_ < 0 ? 0.0 : time_s - last_time_s_;
  const double v = stack_->speed.mps();
  if (dt > 0 && v >= kBeltMinSpeedMps && std::fabs(wheel_deg) >= kBeltMinWheelDeg) {
    expected_turn_rad_ += v * std::tan(runtime::deg_to_rad(wheel_deg)) / config_.wheelbase_m * dt;
    measured_turn_rad_ += runtime::wrap_angle(heading_rad - last_heading_rad_);
  }
  if (window_start_s_ < 0) window_start_s_ = time_s;
  if (time_s - window_start_s_ >= 1.0) {
    if (std::fabs(expected_turn_rad_) >= kBeltMinTurnRad) {
      const double ratio = measured_turn_rad_ / expected_turn_rad_;
      slipping_windows_ = ratio < kBeltRatio ? slipping_windows_ + 1 : 0;
      if (slipping_windows_ >= kBeltWindows) {
        char text[128];
        std::snprintf(text, sizeof text,
                      "steer: the belt slips or the clutch is out (the vehicle turns %.0f%% of what the wheels' "
                      "encoder says)",
                      100.0 * ratio);
        fault(text);
      }
    }
    window_start_s_ = time_s;
    expected_turn_rad_ = measured_turn_rad_ = 0.0;
  }
}

bool HummerBody::check_actuators(double time_s) {
  HummerStack& s = *stack_;
  double tpi_v = 0.0, pot_v = 0.0, pedal = 0.0;
  if (!s.counter.read_volts(stack::kAdThrottlePosition, &tpi_v) ||
      !s.counter.read_volts(stack::kAdBrakePotentiometer, &pot_v)) {
    fault(s.counter.error());
    return false;
  }
  if (!s.brake.read_fraction(&pedal)) {
    fault(s.brake.error());
    return false;
  }
  const double servo = sensor_fraction(tpi_v), estimate = s.throttle.estimate(time_s);
  char text[176];
  if (s.throttle.pulsing(time_s)) {
    throttle_pulsed_ = true;
  } else {
    const double asked = estimate - throttle_anchor_;
    const double moved = asked >= 0 ? servo - throttle_anchor_ : throttle_anchor_ - servo;
    if (throttle_pulsed_ && std::fabs(asked) >= kThrottleMinAsked)
      throttle_misses_ = moved < kThrottleRatio * std::fabs(asked) ? throttle_misses_ + 1 : 0;
    if (throttle_misses_ >= kThrottleMisses) {
      std::snprintf(text, sizeof text,
                    "throttle: the servo does not follow its pulses: the TPI moved %.0f%% of the %.0f%% they gave "
                    "(stuck, or the clutch is out)",
                    100.0 * std::max(0.0, moved), 100.0 * std::fabs(asked));
      fault(text);
      return false;
    }
    throttle_pulsed_ = false;
    throttle_anchor_ = std::clamp(servo, 0.0, 1.0);
    s.throttle.correct(time_s, throttle_anchor_);
  }
  const double pot = sensor_fraction(pot_v);
  brake_off_cycles_ = std::fabs(pot - pedal) > kBrakeOffFraction ? brake_off_cycles_ + 1 : 0;
  if (brake_off_cycles_ >= kBrakeOffCycles) {
    std::snprintf(text, sizeof text,
                  "brake: the pedal stands at %.0f%% (potentiometer) where the encoder says %.0f%% (the clutch is out)",
                  100.0 * pot, 100.0 * pedal);
    fault(text);
    return false;
  }
  return true;
}

bool HummerBody::sense(double time_s, runtime::Perception& out) {
  ++stats_.senses;
  HummerStack& s = *stack_;
  if (faulted(nullptr)) {
    s.speed.stop(time_s);  // the safe state, for as long as it lasts
    return false;
  }
  double heading = 0.0;
  std::uint32_t pulses = 0;
  if (!read_heading(&heading) || !s.counter.read_pulses(&pulses)) {
    fault(s.counter.error());
    s.speed.stop(time_s);
    return false;
  }
  // The emergency stop first: its loop open, the vehicle stops this cycle.
  double estop_v = 0.0;
  if (!s.counter.read_volts(stack::kAdEmergencyStop, &estop_v)) {
    fault(s.counter.error());
    s.speed.stop(time_s);
    return false;
  }
  if (estop_v < stack::kEmergencyStopThresholdV) {
    char text[112];
    std::snprintf(text, sizeof text, "emergency stop: the e-stop's loop is open (%.1f V)", estop_v);
    fault(text);
    s.speed.stop(time_s);
    return false;
  }
  const double distance_m = static_cast<double>(pulses - last_pulses_) / stack::kDistancePulsesPerM;
  last_pulses_ = pulses;
  const double mean_heading = last_heading_rad_ + runtime::wrap_angle(heading - last_heading_rad_) / 2.0;
  const double offset = heading_offset_rad_;
  pose_.position_m += distance_m * runtime::Vec2(std::cos(mean_heading + offset), std::sin(mean_heading + offset));
  pose_.heading_rad = runtime::wrap_angle(heading + offset);

  // The speed loop.
  const bool stopping = safe_ || set_speed_mps_ <= 0.0;
  const bool speed_ok = stopping ? s.speed.stop(time_s) : s.speed.update(time_s);
  if (!speed_ok) {
    fault(s.speed.error());
    s.speed.stop(time_s);
    return false;
  }

  // The wheels: turned while the vehicle goes and is not stopping; else a move still
  // running is stopped where they are (at a crawl the belt slips).
  if (stopping || !s.steer.can_turn()) {
    if (!s.steer.hold()) {
      fault(s.steer.error());
      s.speed.stop(time_s);
      return false;
    }
  } else {
    double wheel_deg = wanted_wheel_deg_;
    if (heading_mode_) {
      wheel_deg = runtime::rad_to_deg(config_.heading_gain * runtime::wrap_angle(wanted_heading_rad_ - pose_.heading_rad));
    }
    wheel_deg = std::clamp(wheel_deg, -stack::kSteerMaxDeg, stack::kSteerMaxDeg);
    if (std::fabs(wheel_deg - s.steer.commanded_deg()) > kSteerDeadbandDeg) {
      if (!s.steer.set_angle(wheel_deg)) {
        fault(s.steer.error());
        s.speed.stop(time_s);
        return false;
      }
      ++stats_.steer_moves;
    }
  }
  double wheel_deg = 0.0;
  bool brake_stalled = false;
  if (!s.steer.read_angle(&wheel_deg)) fault(s.steer.error());
  if (!s.brake.stalled(&brake_stalled)) fault(s.brake.error());
  if (brake_stalled) fault("brake: its chip's position error is beyond the limit (the brake is stuck)");
  check_belt(time_s, heading, wheel_deg);
  check_actuators(time_s);
  last_heading_rad_ = heading;
  last_time_s_ = time_s;
  if (faulted(nullptr)) {
    s.speed.stop(time_s);
    return false;
  }

  out.pose = pose_;
  out.speed_mps = s.speed.mps();
  out.steer_rad = runtime::deg_to_rad(wheel_deg);
  return true;
}

void HummerBody::act(double time_s, const runtime::Command& command) {
  static_cast<void>(time_s);
  if (command.mode == runtime::CommandMode::steer_speed) {
    heading_mode_ = false;
    wanted_wheel_deg_ = runtime::rad_to_deg(command.steer_rad);
    set_speed_mps_ = std::clamp(command.speed_mps, 0.0, config_.max_speed_mps);
  } else {
    const double length = command.velocity_mps.norm();
    set_speed_mps_ = std::min(length, config_.max_speed_mps);
    heading_mode_ = length > 1e-6;
    if (heading_mode_) wanted_heading_rad_ = std::atan2(command.velocity_mps.y(), command.velocity_mps.x());
    wanted_wheel_deg_ = 0.0;
  }
  stack_->speed.set_mph(set_speed_mps_ / stack::kMpsPerMph);
  safe_ = false;
}

void HummerBody::safe_stop(double time_s) {
  if (!safe_) ++stats_.safe_stops;
  safe_ = true;
  set_speed_mps_ = 0.0;
  stack_->speed.set_mph(0.0);
  stack_->speed.stop(time_s);
}

}  // namespace cohort::hw::hummer
