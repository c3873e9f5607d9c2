#pragma once
/// An emulated LM629 motion controller (hummer/lm629.hpp): the host's side (command
/// port and status byte, data port, the command set with its word counts) and the
/// motor's (an encoder in, a drive out), sampled every lm629::kSamplePeriodS.
/// - RESET: gains zero, motor off, status 0x84.
/// - LFIL loads kp, ki, kd and the integration limit into a buffer; UDF applies it.
/// - LTRJ loads acceleration, velocity and position (absolute or relative) and the
///   mode into a buffer; STT applies it and turns the motor on, the trajectory starting
///   from where the motor is.
/// - The trajectory generator: position mode a trapezoid to the position (status 0x04
///   when there), velocity mode a ramp to the velocity, forward or back; stop smoothly
///   decelerates, stop abruptly stops the desired position, motor off turns it off.
/// - The filter, each sample: e = desired - real, u = kp e / 8 + kd d / 8 +
///   clamp(ki S / 256, +-il), d the change of e over the derivative sampling interval, S
///   the sum of e (not grown once the integral term is at its limit); the drive is u
///   over 2047, clamped to +-1 (Cohort's scaling of the gains).
/// - LPEI: |e| above the threshold raises 0x20; LPES: also turns the motor off (0x80,
///   zero drive) until the next STT. While it is off, the desired position follows the
///   real one.
/// - SBPA / SBPR: 0x40 when the real position reaches the breakpoint.
/// - RSTI clears the status bits (6..1) its mask has at 0. MSKI, DFH, SIP, PORT8 and
///   PORT12 are taken (no interrupt line, index or DAC port here).
/// - Command error (0x02): an opcode that is none, data written with nothing to load,
///   data read with nothing to read, a command before the last one's data is complete.
/// - Busy (0x01): after every byte the host writes and every data byte it reads, until
///   the host's next status read returns it.

#include "cohort/hw/emulator/emulated_bus.hpp"

#include <array>
#include <cstdint>

namespace cohort::hw::emulator {

struct Lm629Stats {
  std::uint64_t commands = 0;
  std::uint64_t command_errors = 0;
  std::uint64_t position_error_stops = 0;  ///< Times LPES turned the motor off.
};

class Lm629Chip final : public RegisterDevice {
 public:
  Lm629Chip();

  // Host side: offset 0 the command port and status, offset 1 the data port.
  std::uint8_t read_register(std::uint16_t offset) override;
  void write_register(std::uint16_t offset, std::uint8_t value) override;

  /// Motor side: the encoder's count (the real position).
  void set_encoder(std::int32_t counts) { real_ = counts; }
  /// The drive to the motor, -1 .. 1 (0 while the motor is off).
  double drive() const { return motor_off_ ? 0.0 : drive_; }
  /// One sample period: the trajectory generator, the filter, the error limits.
  void sample();

  /// Fault switch: the next command the host gives raises a command error.
  void inject_command_error() { inject_error_ = true; }

  bool motor_off() const { return motor_off_; }
  /// The status byte as the host would read it (busy aside).
  std::uint8_t status() const { return static_cast<std::uint8_t>(status_ | (motor_off_ ? 0x80 : 0)); }
  double desired_position() const { return desired_; }
  std::int32_t real_position() const { return real_; }
  const Lm629Stats& stats() const { return stats_; }

 private:
  void begin(std::uint8_t opcode);
  void take_word_byte(std::uint8_t value);
  void finish_input();
  void queue_output(std::uint32_t value, int bytes);
  void reset();
  void start();
  void raise_error();

  // The command being given and its data.
  std::uint8_t opcode_ = 0xFF;
  int input_bytes_left_ = 0;
  std::array<std::uint8_t, 16> input_{};
  int input_count_ = 0;
  std::array<std::uint8_t, 4> output_{};
  int output_count_ = 0;
  int output_next_ = 0;

  // Buffers applied by UDF and STT.
  struct Filter {
    std::uint16_t kp = 0, ki = 0, kd = 0, il = 0;
    int derivative_interval = 1;
  };
  Filter filter_buffer_, filter_;
  std::uint16_t trajectory_control_ = 0;
  std::uint32_t acceleration_buffer_ = 0, velocity_buffer_ = 0;
  std::int32_t position_buffer_ = 0;

  // The trajectory.
  double acceleration_ = 0.0;  // counts/sample^2
  double velocity_max_ = 0.0;  // counts/sample
  double target_ = 0.0;
  bool velocity_mode_ = false;
  bool forward_ = true;
  bool stopping_ = false;
  bool moving_ = false;
  double desired_ = 0.0;
  double velocity_ = 0.0;  // counts/sample, signed

  // The filter.
  std::int32_t real_ = 0;
  double drive_ = 0.0;
  double integral_ = 0.0;
  double last_error_ = 0.0;
  double derivative_ = 0.0;
  int derivative_count_ = 0;
  std::array<std::int32_t, 16> velocity_history_{};
  int history_next_ = 0;

  std::uint16_t error_threshold_ = 0x7FFF;
  bool stop_on_error_ = false;
  bool motor_off_ = true;
  std::int32_t breakpoint_ = 0;
  bool breakpoint_armed_ = false;
  std::uint8_t status_ = 0;
  bool busy_ = false;
  bool inject_error_ = false;
  Lm629Stats stats_;
};

}  // namespace cohort::hw::emulator
