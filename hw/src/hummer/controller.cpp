#include "cohort/hw/hummer/controller.hpp"

#include "cohort/hw/hummer/lm629.hpp"

#include <algorithm>

namespace cohort::hw::hummer {

namespace {
// A busy chip answers within microseconds; this many status reads is far beyond that.
constexpr int kMaxPolls = 2000;
}  // namespace

Controller::Controller(RegisterBus& bus, std::uint16_t base, std::string name)
    : bus_(bus), command_port_(base), data_port_(static_cast<std::uint16_t>(base + 1)), name_(std::move(name)) {}

bool Controller::fail(const std::string& what) {
  error_ = name_ + ": " + what;
  return false;
}

bool Controller::wait_ready() {
  switch (wait_for_bits(bus_, command_port_, lm629::kStatusBusy, 0, kMaxPolls)) {
    case WaitResult::ready:
      return true;
    case WaitResult::timed_out:
      return fail("the chip stays busy");
    case WaitResult::bus_failed:
      break;
  }
  return fail("cannot read the bus (" + bus_.name() + ")");
}

bool Controller::command(std::uint8_t opcode, const char* what) {
  if (!wait_ready()) return false;
  if (!bus_.write(command_port_, opcode)) return fail(std::string("cannot write ") + what + " on " + bus_.name());
  return true;
}

bool Controller::write_word(std::uint16_t word) {
  if (!wait_ready()) return false;
  if (!bus_.write(data_port_, static_cast<std::uint8_t>(word >> 8)) ||
      !bus_.write(data_port_, static_cast<std::uint8_t>(word & 0xFF))) {
    return fail("cannot write data on " + bus_.name());
  }
  return true;
}

bool Controller::check_after(const char* what) {
  std::uint8_t status = 0;
  switch (wait_for_bits(bus_, command_port_, lm629::kStatusBusy, 0, kMaxPolls, &status)) {
    case WaitResult::ready:
      break;
    case WaitResult::timed_out:
      return fail("the chip stays busy");
    case WaitResult::bus_failed:
      return fail("cannot read the bus (" + bus_.name() + ")");
  }
  if ((status & lm629::kStatusCommandError) == 0) return true;
  ++command_errors_;
  const std::string message = std::string("command error after ") + what;
  // Clear the flag so that the next command's check is its own.
  if (command(lm629::kRsti, "RSTI")) write_word(static_cast<std::uint16_t>(~lm629::kStatusCommandError & 0xFF));
  return fail(message);
}

bool Controller::reset() {
  if (!command(lm629::kReset, "RESET")) return false;
  std::uint8_t status = 0;
  if (wait_for_bits(bus_, command_port_, lm629::kStatusBusy | lm629::kStatusMotorOff, lm629::kStatusMotorOff,
                    kMaxPolls, &status) != WaitResult::ready) {
    return fail("no answer to RESET (status " + std::to_string(status) + ")");
  }
  return true;
}

bool Controller::set_filter(const FilterGains& g) {
  const int interval = std::clamp(g.derivative_interval_samples, 1, 256) - 1;
  const std::uint16_t control =
      static_cast<std::uint16_t>((interval << 8) | lm629::kLoadKp | lm629::kLoadKi | lm629::kLoadKd | lm629::kLoadIl);
  auto word = [](std::uint16_t w) { return std::min(w, lm629::kMaxWord); };
  return command(lm629::kLfil, "LFIL") && write_word(control) && write_word(word(g.kp)) && write_word(word(g.ki)) &&
         write_word(word(g.kd)) && write_word(word(g.integration_limit)) && check_after("LFIL") &&
         command(lm629::kUdf, "UDF") && check_after("UDF");
}

bool Controller::load_trajectory(const Trajectory& t) {
  std::uint16_t control = lm629::kLoadAcceleration | lm629::kLoadVelocity;
  if (t.velocity_mode) {
    control |= lm629::kVelocityMode;
    if (t.forward) control |= lm629::kForward;
  } else {
    control |= lm629::kLoadPosition;
    if (t.position_relative) control |= lm629::kPositionRelative;
  }
  const std::uint32_t a = lm629::acceleration_word(t.acceleration_counts_s2);
  const std::uint32_t v = lm629::velocity_word(t.velocity_counts_s);
  const auto p = static_cast<std::uint32_t>(t.position_counts);
  bool ok = command(lm629::kLtrj, "LTRJ") && write_word(control) && write_word(static_cast<std::uint16_t>(a >> 16)) &&
            write_word(static_cast<std::uint16_t>(a)) && write_word(static_cast<std::uint16_t>(v >> 16)) &&
            write_word(static_cast<std::uint16_t>(v));
  if (ok && !t.velocity_mode) {
    ok = write_word(static_cast<std::uint16_t>(p >> 16)) && write_word(static_cast<std::uint16_t>(p));
  }
  return ok && check_after("LTRJ");
}

bool Controller::start() { return command(lm629::kStt, "STT") && check_after("STT"); }

bool Controller::move(const Trajectory& trajectory) { return load_trajectory(trajectory) && start(); }

bool Controller::stop_smoothly() {
  return command(lm629::kLtrj, "LTRJ") && write_word(lm629::kStopSmoothly) && check_after("LTRJ") && start();
}

bool Controller::stop_abruptly() {
  return command(lm629::kLtrj, "LTRJ") && write_word(lm629::kStopAbruptly) && check_after("LTRJ") && start();
}

bool Controller::motor_off() {
  return command(lm629::kLtrj, "LTRJ") && write_word(lm629::kMotorOff) && check_after("LTRJ") && start();
}

bool Controller::set_position_error_stop(std::uint16_t counts) {
  return command(lm629::kLpes, "LPES") && write_word(std::min(counts, lm629::kMaxWord)) && check_after("LPES");
}

bool Controller::set_position_error_flag(std::uint16_t counts) {
  return command(lm629::kLpei, "LPEI") && write_word(std::min(counts, lm629::kMaxWord)) && check_after("LPEI");
}

bool Controller::clear_status(std::uint8_t bits) {
  return command(lm629::kRsti, "RSTI") && write_word(static_cast<std::uint16_t>(~bits & 0xFF)) && check_after("RSTI");
}

bool Controller::read_bytes(std::uint8_t opcode, const char* what, int bytes, std::uint32_t* value) {
  if (!command(opcode, what)) return false;
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; i += 2) {
    if (!wait_ready()) return false;
    std::uint8_t hi = 0, lo = 0;
    if (!bus_.read(data_port_, &hi) || !bus_.read(data_port_, &lo)) {
      return fail("cannot read the bus (" + bus_.name() + ")");
    }
    v = (v << 16) | (std::uint32_t{hi} << 8) | lo;
  }
  if (!check_after(what)) return false;
  *value = v;
  return true;
}

bool Controller::read_real_position(std::int32_t* counts) {
  std::uint32_t v = 0;
  if (!read_bytes(lm629::kRdrp, "RDRP", 4, &v)) return false;
  *counts = static_cast<std::int32_t>(v);
  return true;
}

bool Controller::read_desired_position(std::int32_t* counts) {
  std::uint32_t v = 0;
  if (!read_bytes(lm629::kRddp, "RDDP", 4, &v)) return false;
  *counts = static_cast<std::int32_t>(v);
  return true;
}

bool Controller::read_real_velocity(double* counts_s) {
  std::uint32_t v = 0;
  if (!read_bytes(lm629::kRdrv, "RDRV", 2, &v)) return false;
  *counts_s = static_cast<std::int16_t>(v) / (lm629::kVelocityWindowSamples * lm629::kSamplePeriodS);
  return true;
}

bool Controller::read_desired_velocity(double* counts_s) {
  std::uint32_t v = 0;
  if (!read_bytes(lm629::kRddv, "RDDV", 4, &v)) return false;
  *counts_s = v / 65536.0 / lm629::kSamplePeriodS;
  return true;
}

bool Controller::read_signals(std::uint16_t* signals) {
  std::uint32_t v = 0;
  if (!read_bytes(lm629::kRdsigs, "RDSIGS", 2, &v)) return false;
  *signals = static_cast<std::uint16_t>(v);
  return true;
}

bool Controller::read_integration_sum(std::int16_t* sum) {
  std::uint32_t v = 0;
  if (!read_bytes(lm629::kRdsum, "RDSUM", 2, &v)) return false;
  *sum = static_cast<std::int16_t>(v);
  return true;
}

bool Controller::read_status(ChipStatus* status) {
  std::uint8_t byte = 0;
  if (!bus_.read(command_port_, &byte)) return fail("cannot read the bus (" + bus_.name() + ")");
  status->byte = byte;
  return true;
}

}  // namespace cohort::hw::hummer
