#include "cohort/hw/emulator/hummer_vehicle.hpp"

#include "cohort/hw/hummer/lm629.hpp"
#include "cohort/hw/hummer/stack_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cohort::hw::emulator {

namespace stack = hummer::stack;

namespace {

constexpr double kDt = hummer::lm629::kSamplePeriodS;
constexpr double kMotorLagS = 0.02;
constexpr double kBrakeFullSpeedCounts = 8000.0;  // released to down in 0.5 s
constexpr double kBrakeSpringDrive = 0.25;        // the pedal's spring, as drive, when down
constexpr double kSteerFullSpeedCounts = 4000.0;  // 40 deg/s of the wheels
constexpr double kWheelStopDeg = 32.5;
constexpr double kBeltHoldsAboveMps = 0.3;
constexpr double kMassKg = 2400.0;
constexpr double kWheelbaseM = 3.3;
constexpr double kEngineForceN = 8000.0;
constexpr double kIdleCreepN = 300.0;
constexpr double kEngineLagS = 0.4;
constexpr double kBrakeForceN = 24000.0;
constexpr double kRollingCoefficient = 0.015;
constexpr double kDragNPerMps2 = 1.944;  // 1/2 rho Cd A: 1.2 kg/m^3, 0.9, 3.6 m^2
constexpr double kGravity = 9.81;

}  // namespace

std::uint8_t CounterBoard::read_register(std::uint16_t offset) {
  switch (offset) {
    case stack::kCounterDistance:
      latched_ = pulses_;
      return static_cast<std::uint8_t>(latched_);
    case stack::kCounterDistance + 1:
    case stack::kCounterDistance + 2:
    case stack::kCounterDistance + 3:
      return static_cast<std::uint8_t>(latched_ >> (8 * (offset - stack::kCounterDistance)));
    case stack::kCounterAdControl: {
      // The first read after a start finds the conversion running.
      const bool done = !converting_;
      converting_ = false;
      return static_cast<std::uint8_t>((done ? stack::kAdDone : 0) | channel_);
    }
    case stack::kCounterAdLow:
      return static_cast<std::uint8_t>(conversion_ & 0xFF);
    case stack::kCounterAdHigh:
      return static_cast<std::uint8_t>(conversion_ >> 8);
    default:
      return 0xFF;
  }
}

void CounterBoard::write_register(std::uint16_t offset, std::uint8_t value) {
  if (offset != stack::kCounterAdControl) return;
  channel_ = value & 7;
  const double counts = volts_[channel_] / stack::kAdFullScaleV * stack::kAdFullScaleCounts;
  conversion_ = static_cast<std::uint16_t>(std::clamp(std::lround(counts), 0L, long{stack::kAdFullScaleCounts}));
  converting_ = true;
}

void CounterBoard::set_volts(int channel, double volts) {
  if (channel >= 0 && channel < 8) volts_[channel] = volts;
}

HummerVehicle::HummerVehicle(const HummerVehicleDef& def) : slope_(def.slope), uphill_heading_rad_(def.uphill_heading_rad) {
  bus_.map(stack::kBrakePort, 2, &brake_chip_);
  bus_.map(stack::kSteerPort, 2, &steer_chip_);
  bus_.map(stack::kThrottlePort, 2, &throttle_chip_);
  bus_.map(stack::kCounterPort, stack::kCounterPortCount, &counter_);
  truth_.x_m = def.x_m;
  truth_.y_m = def.y_m;
  truth_.heading_rad = def.heading_rad;
  throttle_fraction_ = std::clamp(def.throttle_fraction, 0.0, 1.0);
  truth_.throttle_fraction = throttle_fraction_;
  sample();
}

Lm629Chip& HummerVehicle::chip(Actuator a) {
  switch (a) {
    case Actuator::brake:
      return brake_chip_;
    case Actuator::steer:
      return steer_chip_;
    case Actuator::throttle:
      break;
  }
  return throttle_chip_;
}

void HummerVehicle::set_stuck(Actuator a, bool stuck) {
  (a == Actuator::brake ? brake_ : a == Actuator::steer ? steer_ : throttle_).stuck = stuck;
}

void HummerVehicle::set_clutch_engaged(Actuator a, bool engaged) {
  (a == Actuator::brake ? brake_ : a == Actuator::steer ? steer_ : throttle_).clutch = engaged;
}

void HummerVehicle::set_slope(double slope, double uphill_heading_rad) {
  slope_ = slope;
  uphill_heading_rad_ = uphill_heading_rad;
}

void HummerVehicle::advance(double seconds) {
  carry_s_ += std::max(seconds, 0.0);
  while (carry_s_ >= kDt) {
    carry_s_ -= kDt;
    sample();
  }
}

void HummerVehicle::step_motor(Motor& m, double drive, double full_speed_counts_s, double load_drive) {
  const double want = m.stuck ? 0.0 : (drive - load_drive) * full_speed_counts_s;
  m.speed_counts_s += (want - m.speed_counts_s) * kDt / kMotorLagS;
  if (m.stuck) m.speed_counts_s = 0.0;
  m.position_counts += m.speed_counts_s * kDt;
}

void HummerVehicle::sample() {
  // The chips read their encoders and drive their motors.
  brake_chip_.set_encoder(static_cast<std::int32_t>(std::lround(brake_.position_counts)));
  steer_chip_.set_encoder(static_cast<std::int32_t>(std::lround(steer_.position_counts)));
  throttle_chip_.set_encoder(0);  // no encoder
  brake_chip_.sample();
  steer_chip_.sample();
  throttle_chip_.sample();

  // The brake: the pedal's spring pulls back while the clutch holds it.
  const double pedal = std::clamp(brake_.position_counts / stack::kBrakeFullCounts, 0.0, 1.0);
  step_motor(brake_, brake_chip_.drive(), kBrakeFullSpeedCounts, brake_.clutch ? kBrakeSpringDrive * pedal : 0.0);
  if (brake_.clutch) {
    brake_.position_counts = std::clamp(brake_.position_counts, 0.0, 1.02 * stack::kBrakeFullCounts);
    if (brake_.position_counts <= 0.0 || brake_.position_counts >= 1.02 * stack::kBrakeFullCounts) {
      brake_.speed_counts_s = 0.0;
    }
  }
  truth_.brake_fraction = brake_.clutch ? std::clamp(brake_.position_counts / stack::kBrakeFullCounts, 0.0, 1.0) : 0.0;

  // The steering: the belt carries the motor's movement to the wheels, or slips.
  const double before = steer_.position_counts;
  step_motor(steer_, steer_chip_.drive(), kSteerFullSpeedCounts, 0.0);
  const double moved = steer_.position_counts - before;
  double follow = truth_.speed_mps >= kBeltHoldsAboveMps ? 1.0 : 0.0;
  if (belt_slipping_) follow *= 0.5;
  if (!steer_.clutch) follow = 0.0;
  const double stop_counts = kWheelStopDeg * stack::kSteerCountsPerDeg;
  const double wheel_before = steer_.position_counts - moved - wheel_offset_counts_;
  const double wheel = std::clamp(wheel_before + follow * moved, -stop_counts, stop_counts);
  wheel_offset_counts_ = steer_.position_counts - wheel;
  truth_.wheel_angle_deg = wheel / stack::kSteerCountsPerDeg;
  truth_.belt_slip_deg = wheel_offset_counts_ / stack::kSteerCountsPerDeg;

  // The throttle servo: moves while driven, stays put unpowered.
  if (!throttle_.stuck && throttle_.clutch) {
    throttle_fraction_ =
        std::clamp(throttle_fraction_ + throttle_chip_.drive() * kDt / stack::kThrottleFullTravelS, 0.0, 1.0);
  }
  truth_.throttle_fraction = throttle_fraction_;

  // The vehicle.
  double& v = truth_.speed_mps;
  const double creep = kIdleCreepN * std::max(0.0, 1.0 - v / 3.0);
  truth_.engine_force_n += (truth_.throttle_fraction * kEngineForceN + creep - truth_.engine_force_n) * kDt / kEngineLagS;
  const double grade = slope_ * std::cos(truth_.heading_rad - uphill_heading_rad_) / std::sqrt(1.0 + slope_ * slope_);
  const double push = truth_.engine_force_n - kMassKg * kGravity * grade;
  const double resist = kRollingCoefficient * kMassKg * kGravity + truth_.brake_fraction * kBrakeForceN;
  if (v > 0.0) {
    v = std::max(0.0, v + (push - resist - kDragNPerMps2 * v * v) / kMassKg * kDt);
  } else if (push > resist) {
    v = (push - resist) / kMassKg * kDt;
  }
  const double wheel_rad = truth_.wheel_angle_deg * std::numbers::pi / 180.0;
  truth_.heading_rad = std::remainder(truth_.heading_rad + v * std::tan(wheel_rad) / kWheelbaseM * kDt,
                                      2.0 * std::numbers::pi);
  truth_.x_m += v * std::cos(truth_.heading_rad) * kDt;
  truth_.y_m += v * std::sin(truth_.heading_rad) * kDt;
  truth_.distance_m += v * kDt;
  truth_.time_s += kDt;

  // The sensors.
  if (!pulses_lost_) pulses_ += v * kDt * stack::kDistancePulsesPerM;
  counter_.set_pulses(static_cast<std::uint32_t>(pulses_));
  const double compass_rad = std::numbers::pi / 2.0 - truth_.heading_rad;  // clockwise from north
  counter_.set_volts(stack::kAdCompassSine, stack::kCompassCentreV + stack::kCompassAmplitudeV * std::sin(compass_rad));
  counter_.set_volts(stack::kAdCompassCosine,
                     stack::kCompassCentreV + stack::kCompassAmplitudeV * std::cos(compass_rad));
  counter_.set_volts(stack::kAdEmergencyStop, emergency_stop_ ? 0.0 : stack::kEmergencyStopRunV);
  counter_.set_volts(stack::kAdThrottlePosition,
                     stack::kPositionSensorZeroV + stack::kPositionSensorSpanV * truth_.throttle_fraction);
  counter_.set_volts(stack::kAdBrakePotentiometer,
                     stack::kPositionSensorZeroV + stack::kPositionSensorSpanV * truth_.brake_fraction);
}

}  // namespace cohort::hw::emulator
