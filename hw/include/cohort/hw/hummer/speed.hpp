#pragma once
/// The Speed class (report, section 5.2.2): holds a ground speed with the throttle and
/// the brake, called in a loop at 4 Hz or faster. It reads the speed from the counter
/// (the pulses over the last half second). Below the set speed it releases the brake and
/// adds throttle; above it, it takes throttle away, and if the vehicle does not slow it
/// brakes, gently (one effort, PI on the speed's error: positive is throttle, negative
/// brake). On stop(), or a set speed of 0, it closes the throttle and brakes to a steady
/// stop, and holds it for as long as it is called. Lost distance pulses are a fault: a
/// deceleration no brake can give, or no pulse for 3 s with the throttle open; then it
/// stops as above without a speed. A cycle longer than a second, or one whose pulses
/// say more than the vehicle's top speed (a stall of the host or of the stack), is a
/// missed cycle: not judged, and the speed is measured afresh from it.

#include "cohort/hw/hummer/brake.hpp"
#include "cohort/hw/hummer/counter.hpp"
#include "cohort/hw/hummer/throttle.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace cohort::hw::hummer {

struct SpeedConfig {
  double kp_per_mps = 0.15;         ///< Effort per m/s of error.
  double ki_per_m = 0.05;           ///< Effort per m of error (the integral).
  double brake_per_effort = 0.5;    ///< Pedal fraction per unit of negative effort.
  double max_running_brake = 0.3;   ///< The most brake while holding a speed.
  double stop_brake = 0.5;          ///< The pedal a stop ends on.
  double stop_brake_rate_per_s = 0.25;  ///< How fast a stop presses it.
};

class Speed {
 public:
  /// Drives `brake` and `throttle`, reads `counter` (all must outlive it).
  Speed(Brake& brake, Throttle& throttle, Counter& counter, const SpeedConfig& config = {});
  /// The speed to hold, mph (>= 0; 0 stops).
  void set_mph(double mph);
  double set_mph() const { return set_mps_ / 0.44704; }
  /// One cycle at body time `time_s` (at least 4 a second): reads the speed, then
  /// throttle and brake toward the set speed, or the stop. False when a device fails or
  /// the pulses are found lost (error(); a fault found stays).
  bool update(double time_s);
  /// One stopping cycle: as update() with a set speed of 0 (call it each cycle).
  bool stop(double time_s);
  /// The measured speed (over the last half second).
  double mps() const { return measured_mps_; }
  /// The speed over the last cycle alone: it lags less than mps() when the vehicle
  /// brakes (for Steer, whose belt slips when the wheels turn at a crawl).
  double last_cycle_mps() const { return cycle_mps_; }
  double mph() const { return measured_mps_ / 0.44704; }
  /// The counter's pulses lost (a latched fault); error() says how it was seen.
  bool pulses_lost() const { return pulses_lost_; }
  const std::string& error() const { return error_; }
  /// Cycles found missed and not judged: longer than a second (the host stalled), or
  /// with more pulses than the vehicle's top speed gives (the stack stalled, then
  /// counted them all at once). The speed is measured afresh after one.
  std::uint64_t missed_cycles() const { return missed_cycles_; }

 private:
  bool measure(double time_s);
  bool judge_cycle(std::uint32_t cycle, double dt, double time_s);
  bool stopping_cycle(double time_s);
  bool fail(const std::string& what);

  Brake& brake_;
  Throttle& throttle_;
  Counter& counter_;
  SpeedConfig config_;
  double set_mps_ = 0.0;
  double measured_mps_ = 0.0;
  double cycle_mps_ = 0.0;  // over the last cycle alone
  double empty_after_mps_ = 0.0;  // a cycle with no pulse came after one this fast (0: none)
  double empty_for_s_ = 0.0;      // that cycle's length
  double integral_ = 0.0;
  double last_time_s_ = -1.0;
  double brake_target_ = 0.0;
  double open_since_s_ = -1.0;  // since when the throttle is open with no pulse
  bool pulses_lost_ = false;
  std::uint64_t missed_cycles_ = 0;
  struct Reading {
    double time_s = 0.0;
    std::uint32_t pulses = 0;
  };
  std::array<Reading, 64> readings_{};
  int count_ = 0;
  int next_ = 0;
  std::string error_;
};

}  // namespace cohort::hw::hummer
