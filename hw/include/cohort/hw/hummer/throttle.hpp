#pragma once
/// The Throttle class (report, section 5.2.2): the cruise-control servo's LM629, with
/// no encoder. A pulse applies full voltage for a set time with one command: LPES at
/// the largest error, then a velocity-mode trajectory whose desired position passes
/// that error after exactly the pulse's time, so the chip turns the motor off by itself
/// (the servo then holds where it is). If the software dies after the command, the
/// throttle stops moving all the same. Where the servo is, is the sum of the pulses
/// (open-loop: the TPI on the A/D is not used, as in the report); closing drives it to
/// its stop, which makes that sum true again.

#include "cohort/hw/hummer/controller.hpp"

namespace cohort::hw::hummer {

class Throttle final : public Controller {
 public:
  explicit Throttle(RegisterBus& bus);
  /// Resets the chip and loads the gains that saturate the drive at once. The servo is
  /// taken to be closed (call close() to make it so).
  bool initialize();
  /// Drives the servo open (`open`) or closed for `duration_s` (> 0, at most
  /// kMaxPulseS) from body time `time_s`. A pulse still running is cut short (and the
  /// estimate says so).
  bool pulse(double time_s, double duration_s, bool open);
  /// Pulses closed for as long as the estimate says plus a margin, to the servo's stop;
  /// cut to kMaxPulseS (repeat to close more).
  bool close(double time_s);
  /// Moves the estimate toward `fraction` (0..1) with one pulse of at most
  /// `max_duration_s`; nothing when within half a percent.
  bool move_toward(double time_s, double fraction, double max_duration_s);
  /// The servo is at `fraction` (its TPI says so), no pulse running: the estimate goes
  /// on from there. (Pulses' timing over a slow bus drifts the estimate.)
  void correct(double time_s, double fraction);
  /// Where the servo is, from the pulses (0 closed .. 1 open), at `time_s`.
  double estimate(double time_s) const;
  /// Whether a pulse is still running at `time_s`.
  bool pulsing(double time_s) const { return time_s < pulse_end_s_; }

  /// The longest pulse: the chip's largest error at the slowest useful velocity.
  static constexpr double kMaxPulseS = 2.5;

 private:
  double estimate_at_start_ = 0.0;  // before the current pulse
  double pulse_start_s_ = 0.0;
  double pulse_end_s_ = 0.0;
  double direction_ = 0.0;  // +1 opening, -1 closing
};

}  // namespace cohort::hw::hummer
