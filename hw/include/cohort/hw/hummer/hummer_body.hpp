#pragma once
/// The Hummer as a robot's body (body/body.hpp), on its PC104 stack (HummerStack).
/// - Sense: the compass gives the heading, the counter's pulses the distance, and the
///   pose is their dead reckoning from the start pose (the compass's heading unless
///   one is given); the speed is the Speed class's; the wheels' angle the steering's
///   encoder. The body's loop runs here, at the server's rate (10 Hz, more than the
///   report's 4 Hz): Speed toward the set speed (or its stop), and the wheels to
///   their angle while the vehicle goes 1 mph and is not stopping; below that, or
///   stopping, a move of the wheels still running is stopped where they are (Steer's
///   hold: at a crawl the belt would slip).
/// - Act: a steer-and-speed command (UGV) is the wheels' angle and the set speed; a
///   velocity command (AuRA; the operator's compass heading and mph) is a heading loop
///   on the compass (the wheels turned `heading_gain` times the heading error) and the
///   vector's length as the set speed.
/// - The safe state (the server's: the robot's commands stopped for its timeout, the
///   robot gone, a fault): the throttle closed and the brake pressed to a steady stop,
///   held until the next command.
/// - The emergency stop (its loop on the A/D, opened by the button, its radio or a
///   broken wire): read first each cycle; open, it is a fault as below, so the vehicle
///   brakes to a stop that cycle and stays stopped, whatever the commands, until the
///   robot is restarted. The command timeout and the robot gone are the server's.
/// - Faults, latched: a chip's command error or a device that does not answer (the
///   class's error), a stuck brake (its chip's position error), a slipping steering belt
///   or the steering's clutch disengaged (the compass turns much less than the wheels'
///   encoder says it should), the counter's pulses lost (Speed), a throttle stuck or its
///   clutch disengaged (the TPI does not follow the throttle's pulses), the brake's
///   clutch disengaged (the pedal's potentiometer does not follow its encoder). Then
///   sense fails, the body stays in its safe state, and faulted() says why, for the
///   robot's status. With the brake's clutch out the safe state cannot brake: the
///   throttle closed, the vehicle rolls to a stop.

#include "cohort/body/body.hpp"
#include "cohort/hw/hummer/hummer_stack.hpp"
#include "cohort/runtime/geometry.hpp"

#include <memory>
#include <mutex>
#include <string>

namespace cohort::hw::hummer {

/// The robot's commands stopped this long, the body is put in its safe state (the
/// server's timeout for a Hummer), s.
inline constexpr double kCommandTimeoutS = 0.25;

struct HummerBodyConfig {
  /// Where the vehicle stands when the body starts (world frame); without one the
  /// dead reckoning starts at the origin. The heading is the compass's unless
  /// `start_heading_given`.
  runtime::Vec2 start_position_m = runtime::Vec2::Zero();
  bool start_heading_given = false;
  double start_heading_rad = 0.0;
  double max_speed_mps = 20.0 * 0.44704;  ///< No set speed above this.
  double heading_gain = 1.0;              ///< Wheel angle per heading error (rad/rad).
  double wheelbase_m = 3.3;               ///< For the belt's check.
};

struct HummerBodyStats {
  std::uint64_t senses = 0;
  std::uint64_t steer_moves = 0;
  std::uint64_t safe_stops = 0;
};

class HummerBody final : public body::Body {
 public:
  /// Serves `stack` (set up). Null with `error` when its first reads fail.
  static std::unique_ptr<HummerBody> create(std::unique_ptr<HummerStack> stack, const HummerBodyConfig& config,
                                            std::string* error);
  std::string_view type() const override { return "hummer"; }
  bool sense(double time_s, runtime::Perception& out) override;
  void act(double time_s, const runtime::Command& command) override;
  void safe_stop(double time_s) override;
  bool faulted(std::string* why) const override;

  HummerStack& stack() { return *stack_; }
  /// In the safe state now.
  bool safe() const { return safe_; }
  const HummerBodyStats& stats() const { return stats_; }

 private:
  HummerBody(std::unique_ptr<HummerStack> stack, const HummerBodyConfig& config);
  bool read_heading(double* heading_rad);
  void fault(const std::string& why);
  void check_belt(double time_s, double heading_rad, double wheel_deg);
  bool check_actuators(double time_s);

  std::unique_ptr<HummerStack> stack_;
  HummerBodyConfig config_;
  runtime::Pose2 pose_;
  double heading_offset_rad_ = 0.0;  // the start pose's heading less the compass's then
  std::uint32_t last_pulses_ = 0;
  bool safe_ = true;
  bool heading_mode_ = false;       // a velocity command: steer by the heading
  double wanted_heading_rad_ = 0.0;
  double wanted_wheel_deg_ = 0.0;
  double set_speed_mps_ = 0.0;
  // The belt's check over windows of a second.
  double window_start_s_ = -1.0;
  double expected_turn_rad_ = 0.0;
  double measured_turn_rad_ = 0.0;
  double last_heading_rad_ = 0.0;
  double last_time_s_ = -1.0;
  int slipping_windows_ = 0;
  // The throttle's check: pulses given since the TPI was last read with none running,
  // and where it said the servo was then.
  bool throttle_pulsed_ = false;
  int throttle_misses_ = 0;
  double throttle_anchor_ = 0.0;
  // The brake's check: cycles in a row its potentiometer is off its encoder.
  int brake_off_cycles_ = 0;
  mutable std::mutex fault_mutex_;
  std::string fault_;
  HummerBodyStats stats_;
};

}  // namespace cohort::hw::hummer
