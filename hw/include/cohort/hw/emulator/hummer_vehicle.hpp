#pragma once
/// The emulated Hummer: its PC104 stack (three LM629 chips and the counter and A/D
/// board on an EmulatedBus at hummer/stack_map.hpp's ports), the actuators behind the
/// chips and the vehicle they drive, in one process, stepped by the caller at the chips'
/// sample period.
/// - The brake: a DC motor with an encoder pushing the pedal against its spring; the
///   pedal brakes the vehicle in proportion.
/// - The steering: a DC motor with an encoder, geared to the steering wheel by a belt
///   that slips when the wheels resist too much (standing still, below 0.3 m/s) or when
///   the belt fault is on (then the wheels follow half of the motor's movement); the
///   front wheels stop at +-32.5 degrees.
/// - The throttle: the cruise-control servo with no encoder (the chip's encoder input
///   reads 0); full drive moves it from closed to open in kThrottleFullTravelS, and it
///   stays where it is when unpowered.
/// - The vehicle (a HMMWV: 2400 kg, 3.3 m wheelbase), forward only: the throttle's
///   engine force (8000 N at full, 300 N of idle creep) after a 0.4 s lag; braking (24 kN
///   with the pedal down); rolling resistance (0.015 g) and air drag; the grade of a
///   plane rising `slope` (rise over run) toward `uphill_heading_rad`. Ackermann
///   steering (kinematic). The distance pickup's pulses feed the counter; a compass
///   reads the heading to the A/D.
/// - Fault switches: an actuator stuck or its clutch disengaged, the belt slipping, the
///   counter's pulses lost, a chip's next command an error.

#include "cohort/hw/emulator/emulated_bus.hpp"
#include "cohort/hw/emulator/lm629_chip.hpp"

#include <cstdint>

namespace cohort::hw::emulator {

/// The actuators, for the fault switches and the chips.
enum class Actuator : std::uint8_t { brake, steer, throttle };

struct HummerVehicleDef {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;          ///< Counter-clockwise from the world's +x.
  double slope = 0.0;                ///< The ground's rise over run, >= 0.
  double uphill_heading_rad = 0.0;   ///< Where the ground rises, as heading_rad.
  double throttle_fraction = 0.0;    ///< Where the servo starts, 0..1.
};

/// The vehicle as it is, for tests, the emulator's account and the plots.
struct HummerTruth {
  double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;
  double speed_mps = 0.0;
  double wheel_angle_deg = 0.0;   ///< The front wheels, + left.
  double belt_slip_deg = 0.0;     ///< The steering motor's encoder less the wheels (the belt's slip so far).
  double brake_fraction = 0.0;    ///< The pedal, 0 released .. 1 down.
  double throttle_fraction = 0.0; ///< The servo, 0 closed .. 1 open.
  double engine_force_n = 0.0;
  double distance_m = 0.0;
  double time_s = 0.0;
};

/// The counter and A/D board.
class CounterBoard final : public RegisterDevice {
 public:
  std::uint8_t read_register(std::uint16_t offset) override;
  void write_register(std::uint16_t offset, std::uint8_t value) override;
  /// The emulator's inputs: the pulses counted so far, each channel's volts.
  void set_pulses(std::uint32_t pulses) { pulses_ = pulses; }
  void set_volts(int channel, double volts);

 private:
  std::uint32_t pulses_ = 0;
  std::uint32_t latched_ = 0;
  double volts_[8] = {};
  int channel_ = 0;
  std::uint16_t conversion_ = 0;
  bool converting_ = false;
};

class HummerVehicle {
 public:
  explicit HummerVehicle(const HummerVehicleDef& def);
  HummerVehicle(const HummerVehicle&) = delete;
  HummerVehicle& operator=(const HummerVehicle&) = delete;

  /// The stack's bus, for the Hummer classes (or a StreamBus's server).
  EmulatedBus& bus() { return bus_; }
  /// Runs the chips, the actuators and the vehicle for `seconds` (>= 0), in whole
  /// samples (the remainder carried to the next call).
  void advance(double seconds);
  const HummerTruth& truth() const { return truth_; }
  Lm629Chip& chip(Actuator a);

  // Fault switches.
  void set_stuck(Actuator a, bool stuck);
  void set_clutch_engaged(Actuator a, bool engaged);
  void set_belt_slipping(bool slipping) { belt_slipping_ = slipping; }
  void set_pulses_lost(bool lost) { pulses_lost_ = lost; }
  /// The emergency stop's button pressed (its loop open) or released.
  void set_emergency_stop(bool pressed) { emergency_stop_ = pressed; }
  void set_slope(double slope, double uphill_heading_rad);

 private:
  struct Motor {
    double position_counts = 0.0;
    double speed_counts_s = 0.0;
    bool stuck = false;
    bool clutch = true;
  };
  void sample();
  void step_motor(Motor& m, double drive, double full_speed_counts_s, double load_drive);

  EmulatedBus bus_;
  Lm629Chip brake_chip_, steer_chip_, throttle_chip_;
  CounterBoard counter_;
  Motor brake_, steer_, throttle_;
  double wheel_offset_counts_ = 0.0;  // motor less wheels, grown by the belt's slip
  double throttle_fraction_ = 0.0;  // the servo, closed 0 .. open 1
  double pulses_ = 0.0;
  bool belt_slipping_ = false;
  bool pulses_lost_ = false;
  bool emergency_stop_ = false;
  double slope_ = 0.0, uphill_heading_rad_ = 0.0;
  double carry_s_ = 0.0;
  HummerTruth truth_;
};

}  // namespace cohort::hw::emulator
