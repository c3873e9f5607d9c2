#include "cohort/hw/emulator/lm629_chip.hpp"

#include "cohort/hw/hummer/lm629.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::hw::emulator {

namespace lm = hummer::lm629;

namespace {

// The bytes of data each input command takes once its control word is known
// (LFIL and LTRJ); -1: the control word decides.
int fixed_input_bytes(std::uint8_t opcode) {
  switch (opcode) {
    case lm::kLpes:
    case lm::kLpei:
    case lm::kMski:
    case lm::kRsti:
      return 2;
    case lm::kSbpa:
    case lm::kSbpr:
      return 4;
    case lm::kLfil:
    case lm::kLtrj:
      return -1;
    default:
      return 0;
  }
}

int bits_set(unsigned v) { return __builtin_popcount(v); }

std::int32_t word32(const std::uint8_t* b) {
  return static_cast<std::int32_t>((std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) |
                                   (std::uint32_t{b[2]} << 8) | b[3]);
}

std::uint16_t word16(const std::uint8_t* b) { return static_cast<std::uint16_t>((b[0] << 8) | b[1]); }

}  // namespace

Lm629Chip::Lm629Chip() { reset(); }

void Lm629Chip::reset() {
  const std::int32_t real = real_;
  const Lm629Stats stats = stats_;
  filter_buffer_ = filter_ = Filter{};
  trajectory_control_ = 0;
  acceleration_buffer_ = velocity_buffer_ = 0;
  position_buffer_ = 0;
  acceleration_ = velocity_max_ = target_ = velocity_ = integral_ = last_error_ = derivative_ = drive_ = 0.0;
  velocity_mode_ = stopping_ = moving_ = false;
  forward_ = true;
  real_ = real;
  desired_ = real;
  velocity_history_.fill(real);
  history_next_ = 0;
  derivative_count_ = 0;
  error_threshold_ = lm::kMaxWord;
  stop_on_error_ = false;
  motor_off_ = true;
  breakpoint_armed_ = false;
  input_bytes_left_ = input_count_ = output_count_ = output_next_ = 0;
  opcode_ = 0xFF;
  status_ = lm::kStatusTrajectoryComplete;  // and motor off
  stats_ = stats;
}

void Lm629Chip::raise_error() {
  status_ |= lm::kStatusCommandError;
  ++stats_.command_errors;
}

std::uint8_t Lm629Chip::read_register(std::uint16_t offset) {
  if (offset == 0) {
    const std::uint8_t s = static_cast<std::uint8_t>((status_ & ~(lm::kStatusBusy | lm::kStatusMotorOff)) | (busy_ ? lm::kStatusBusy : 0) |
                                                     (motor_off_ ? lm::kStatusMotorOff : 0));
    busy_ = false;
    return s;
  }
  busy_ = true;
  if (output_next_ >= output_count_) {
    raise_error();
    return 0;
  }
  return output_[static_cast<std::size_t>(output_next_++)];
}

void Lm629Chip::write_register(std::uint16_t offset, std::uint8_t value) {
  busy_ = true;
  if (offset == 0) {
    begin(value);
  } else {
    take_word_byte(value);
  }
}

void Lm629Chip::begin(std::uint8_t opcode) {
  ++stats_.commands;
  if (input_bytes_left_ > 0) raise_error();  // the last command's data was cut short
  opcode_ = opcode;
  input_bytes_left_ = 0;
  input_count_ = 0;
  output_count_ = output_next_ = 0;
  if (inject_error_) {
    inject_error_ = false;
    raise_error();
    opcode_ = 0xFF;
    return;
  }
  switch (opcode) {
    case lm::kReset:
      reset();
      return;
    case lm::kStt:
      start();
      return;
    case lm::kUdf:
      filter_ = filter_buffer_;
      return;
    case lm::kDfh:
    case lm::kSip:
    case lm::kPort8:
    case lm::kPort12:
      return;
    case lm::kRddp:
      queue_output(static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(desired_))), 4);
      return;
    case lm::kRdrp:
      queue_output(static_cast<std::uint32_t>(real_), 4);
      return;
    case lm::kRdip:
      queue_output(0, 4);
      return;
    case lm::kRddv: {
      const double word = std::fabs(velocity_) * 65536.0;
      queue_output(static_cast<std::uint32_t>(std::min(word, double{lm::kMaxVelocityWord})), 4);
      return;
    }
    case lm::kRdrv: {
      const std::int32_t moved =
          real_ - velocity_history_[static_cast<std::size_t>(history_next_)];
      queue_output(static_cast<std::uint32_t>(std::clamp(moved, -32768, 32767)), 2);
      return;
    }
    case lm::kRdsum: {
      const double term = std::clamp(filter_.ki * integral_ / 256.0, -static_cast<double>(filter_.il), static_cast<double>(filter_.il));
      queue_output(static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(term))), 2);
      return;
    }
    case lm::kRdsigs: {
      std::uint16_t sigs = status_ & 0x7E;
      if (motor_off_) sigs |= 0x80;
      if (forward_) sigs |= 0x1000;
      if (velocity_mode_) sigs |= 0x0800;
      if (!moving_) sigs |= 0x0400;
      if (stop_on_error_) sigs |= 0x0200;
      queue_output(sigs, 2);
      return;
    }
    default: {
      const int bytes = fixed_input_bytes(opcode);
      if (bytes == 0) {  // not an opcode of the chip's
        raise_error();
        opcode_ = 0xFF;
        return;
      }
      input_bytes_left_ = bytes < 0 ? 2 : bytes;  // LFIL, LTRJ: the control word first
      return;
    }
  }
}

void Lm629Chip::queue_output(std::uint32_t value, int bytes) {
  output_count_ = bytes;
  output_next_ = 0;
  for (int i = 0; i < bytes; ++i) {
    output_[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (8 * (bytes - 1 - i)));
  }
}

void Lm629Chip::take_word_byte(std::uint8_t value) {
  if (input_bytes_left_ <= 0) {
    raise_error();
    return;
  }
  input_[static_cast<std::size_t>(input_count_++)] = value;
  --input_bytes_left_;
  if (input_count_ == 2 && (opcode_ == lm::kLfil || opcode_ == lm::kLtrj)) {
    const std::uint16_t control = word16(input_.data());
    if (opcode_ == lm::kLfil) {
      input_bytes_left_ = 2 * bits_set(control & 0x0F);
    } else {
      input_bytes_left_ = 4 * bits_set(control & (lm::kLoadAcceleration | lm::kLoadVelocity | lm::kLoadPosition));
    }
  }
  if (input_bytes_left_ == 0) finish_input();
}

void Lm629Chip::finish_input() {
  const std::uint8_t* b = input_.data();
  switch (opcode_) {
    case lm::kLpes:
    case lm::kLpei:
      error_threshold_ = std::min<std::uint16_t>(word16(b), lm::kMaxWord);
      stop_on_error_ = opcode_ == lm::kLpes;
      break;
    case lm::kRsti: {
      const std::uint8_t clear = static_cast<std::uint8_t>(~word16(b) & 0x7E);
      status_ = static_cast<std::uint8_t>(status_ & ~clear);
      break;
    }
    case lm::kMski:
      break;
    case lm::kSbpa:
    case lm::kSbpr:
      breakpoint_ = word32(b) + (opcode_ == lm::kSbpr ? static_cast<std::int32_t>(std::lround(desired_)) : 0);
      breakpoint_armed_ = true;
      break;
    case lm::kLfil: {
      const std::uint16_t control = word16(b);
      filter_buffer_.derivative_interval = (control >> 8) + 1;
      int at = 2;
      auto next = [&]() {
        const std::uint16_t w = std::min<std::uint16_t>(word16(b + at), lm::kMaxWord);
        at += 2;
        return w;
      };
      if (control & lm::kLoadKp) filter_buffer_.kp = next();
      if (control & lm::kLoadKi) filter_buffer_.ki = next();
      if (control & lm::kLoadKd) filter_buffer_.kd = next();
      if (control & lm::kLoadIl) filter_buffer_.il = next();
      break;
    }
    case lm::kLtrj: {
      const std::uint16_t control = word16(b);
      int at = 2;
      trajectory_control_ = control;
      if (control & lm::kLoadAcceleration) {
        const auto a = static_cast<std::uint32_t>(word32(b + at)) & lm::kMaxVelocityWord;
        acceleration_buffer_ = (control & lm::kAccelerationRelative) ? acceleration_buffer_ + a : a;
        at += 4;
      }
      if (control & lm::kLoadVelocity) {
        const auto v = static_cast<std::uint32_t>(word32(b + at)) & lm::kMaxVelocityWord;
        velocity_buffer_ = (control & lm::kVelocityRelative) ? velocity_buffer_ + v : v;
        at += 4;
      }
      if (control & lm::kLoadPosition) {
        const std::int32_t p = word32(b + at);
        position_buffer_ = (control & lm::kPositionRelative) ? static_cast<std::int32_t>(std::lround(target_)) + p : p;
      }
      break;
    }
    default:
      break;
  }
  opcode_ = 0xFF;
}

void Lm629Chip::start() {
  const std::uint16_t c = trajectory_control_;
  status_ = static_cast<std::uint8_t>(status_ & ~lm::kStatusTrajectoryComplete);
  if (c & lm::kMotorOff) {
    motor_off_ = true;
    moving_ = false;
    velocity_ = 0.0;
    status_ |= lm::kStatusTrajectoryComplete;
    return;
  }
  if (motor_off_) {  // starts from where the motor is
    desired_ = real_;
    velocity_ = 0.0;
    integral_ = 0.0;
    last_error_ = derivative_ = 0.0;
    motor_off_ = false;
  }
  if (c & lm::kStopAbruptly) {
    velocity_ = 0.0;
    moving_ = false;
    target_ = desired_;
    status_ |= lm::kStatusTrajectoryComplete;
    return;
  }
  if (c & lm::kStopSmoothly) {
    stopping_ = true;
    moving_ = true;
    return;
  }
  acceleration_ = acceleration_buffer_ / 65536.0;
  velocity_max_ = velocity_buffer_ / 65536.0;
  velocity_mode_ = (c & lm::kVelocityMode) != 0;
  forward_ = (c & lm::kForward) != 0;
  target_ = position_buffer_;
  stopping_ = false;
  moving_ = true;
}

void Lm629Chip::sample() {
  // The trajectory generator.
  if (!motor_off_ && moving_) {
    const double a = std::max(acceleration_, 1.0 / 65536.0);
    if (stopping_) {
      const double dv = std::min(a, std::fabs(velocity_));
      velocity_ -= std::copysign(dv, velocity_);
      desired_ += velocity_;
      if (velocity_ == 0.0) {
        moving_ = stopping_ = false;
        target_ = desired_;
        status_ |= lm::kStatusTrajectoryComplete;
      }
    } else if (velocity_mode_) {
      const double want = forward_ ? velocity_max_ : -velocity_max_;
      velocity_ += std::clamp(want - velocity_, -a, a);
      desired_ += velocity_;
    } else {
      const double d = target_ - desired_;
      const double direction = d >= 0 ? 1.0 : -1.0;
      double speed = std::fabs(velocity_);
      if (velocity_ * direction < 0) {  // going the wrong way: decelerate first
        velocity_ += direction * std::min(a, speed);
      } else {
        if (speed * speed / (2 * a) >= std::fabs(d) - speed) {
          speed = std::max(speed - a, std::min(a, std::fabs(d)));  // decelerate, creeping the last counts
        } else {
          speed += a;
        }
        velocity_ = direction * std::min(speed, velocity_max_);
      }
      desired_ += velocity_;
      if ((target_ - desired_) * direction <= 0.0) {
        desired_ = target_;
        velocity_ = 0.0;
        moving_ = false;
        status_ |= lm::kStatusTrajectoryComplete;
      }
    }
  }
  if (motor_off_) {
    desired_ = real_;
    drive_ = 0.0;
  }

  // The filter.
  const double e = std::round(desired_) - real_;
  if (!motor_off_) {
    if (++derivative_count_ >= filter_.derivative_interval) {
      derivative_ = e - last_error_;
      last_error_ = e;
      derivative_count_ = 0;
    }
    const double limit = filter_.il;
    double term_i = filter_.ki * integral_ / 256.0;
    if (std::fabs(term_i) < limit || term_i * e < 0) integral_ += e;
    term_i = std::clamp(filter_.ki * integral_ / 256.0, -limit, limit);
    const double u = filter_.kp * e / 8.0 + filter_.kd * derivative_ / 8.0 + term_i;
    drive_ = std::clamp(u / lm::kFullDrive, -1.0, 1.0);
  }

  // The error limits and the breakpoint.
  if (std::fabs(e) > error_threshold_) {
    status_ |= lm::kStatusPositionError;
    if (stop_on_error_ && !motor_off_) {
      motor_off_ = true;
      moving_ = false;
      velocity_ = 0.0;
      drive_ = 0.0;
      ++stats_.position_error_stops;
    }
  }
  const std::int32_t previous =
      velocity_history_[static_cast<std::size_t>((history_next_ + lm::kVelocityWindowSamples - 1) %
                                                 lm::kVelocityWindowSamples)];
  if (breakpoint_armed_ && std::int64_t{real_ - breakpoint_} * (previous - breakpoint_) <= 0) {
    status_ |= lm::kStatusBreakpoint;
    breakpoint_armed_ = false;
  }
  velocity_history_[static_cast<std::size_t>(history_next_)] = real_;
  history_next_ = (history_next_ + 1) % lm::kVelocityWindowSamples;
}

}  // namespace cohort::hw::emulator
