#pragma once
/// The Controller class (report, section 5.2.2): one LM629 embedded motion controller
/// on the register bus, through its command set (hummer/lm629.hpp). The status byte is
/// polled (busy clear) before each command and each data word; after each command the
/// status is read again, and a command error is counted, cleared (RSTI) and the command
/// refused. Steer, Brake and Throttle inherit from it. Positions in encoder counts,
/// velocities in counts/s, accelerations in counts/s^2; the chip's words are made here.

#include "cohort/hw/hummer/register_bus.hpp"

#include <cstdint>
#include <string>

namespace cohort::hw::hummer {

/// LFIL's words (each 0..32767) and the derivative sampling interval.
struct FilterGains {
  std::uint16_t kp = 0;
  std::uint16_t ki = 0;
  std::uint16_t kd = 0;
  std::uint16_t integration_limit = 0;
  int derivative_interval_samples = 1;  ///< 1 .. 256.
};

/// LTRJ's trajectory: to a position (position mode) or at a velocity (velocity mode).
struct Trajectory {
  bool velocity_mode = false;
  bool forward = true;                 ///< Velocity mode: the direction.
  double acceleration_counts_s2 = 0.0; ///< > 0.
  double velocity_counts_s = 0.0;      ///< >= 0: the most in position mode.
  std::int32_t position_counts = 0;    ///< Position mode: the target.
  bool position_relative = false;      ///< The target is relative to the last one.
};

/// What a status read says, for reports.
struct ChipStatus {
  std::uint8_t byte = 0;
  bool motor_off() const { return (byte & 0x80) != 0; }
  bool position_error() const { return (byte & 0x20) != 0; }
  bool trajectory_complete() const { return (byte & 0x04) != 0; }
  bool command_error() const { return (byte & 0x02) != 0; }
};

class Controller {
 public:
  /// The chip whose command port is `base` (data at base + 1) on `bus` (must outlive
  /// it); `name` ("brake", "steer", "throttle") names it in errors.
  Controller(RegisterBus& bus, std::uint16_t base, std::string name);
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// RESET, then waits for the chip to come back (motor off, not busy). Every call
  /// below returns false with error() set when the chip stays busy, the bus fails or
  /// the chip raises a command error.
  bool reset();
  /// LFIL with every word, then UDF.
  bool set_filter(const FilterGains& gains);
  /// LTRJ with acceleration, velocity and (position mode) position; applied on start().
  bool load_trajectory(const Trajectory& trajectory);
  /// STT: the loaded trajectory starts (and the motor is turned on).
  bool start();
  /// load_trajectory then start.
  bool move(const Trajectory& trajectory);
  /// LTRJ stop smoothly, stop abruptly or motor off, then STT.
  bool stop_smoothly();
  bool stop_abruptly();
  bool motor_off();
  /// LPES: beyond `counts` of position error the chip turns the motor off.
  bool set_position_error_stop(std::uint16_t counts);
  /// LPEI: beyond `counts` of position error the chip raises the flag only.
  bool set_position_error_flag(std::uint16_t counts);
  /// RSTI: clears the status bits `bits` has set (0x7E: all that can be).
  bool clear_status(std::uint8_t bits);

  /// The reads: RDRP, RDDP (counts), RDRV (counts/s), RDDV (counts/s), RDSIGS, RDSUM.
  bool read_real_position(std::int32_t* counts);
  bool read_desired_position(std::int32_t* counts);
  bool read_real_velocity(double* counts_s);
  bool read_desired_velocity(double* counts_s);
  bool read_signals(std::uint16_t* signals);
  bool read_integration_sum(std::int16_t* sum);
  /// The status byte, read directly.
  bool read_status(ChipStatus* status);

  /// The last failure ("steer: command error after LTRJ"), empty before any.
  const std::string& error() const { return error_; }
  /// Command errors the chip raised.
  std::uint64_t command_errors() const { return command_errors_; }
  const std::string& name() const { return name_; }

 protected:
  bool fail(const std::string& what);

 private:
  bool wait_ready();
  bool command(std::uint8_t opcode, const char* what);
  bool write_word(std::uint16_t word);
  bool read_bytes(std::uint8_t opcode, const char* what, int bytes, std::uint32_t* value);
  bool check_after(const char* what);

  RegisterBus& bus_;
  std::uint16_t command_port_;
  std::uint16_t data_port_;
  std::string name_;
  std::string error_;
  std::uint64_t command_errors_ = 0;
};

}  // namespace cohort::hw::hummer
