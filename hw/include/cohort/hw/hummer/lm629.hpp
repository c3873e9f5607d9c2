#pragma once
/// The LM628/LM629 precision motion controller's interface (the reference's
/// hardware-protocols.md): opcodes, the status byte, the LFIL and LTRJ control words and
/// the chip's fixed-point units. Used by the Controller and by the emulated chip alone.
/// A chip has two ports: the command port (base; reading it reads the status byte) and
/// the data port (base + 1), through which every word goes high byte first.

#include <cmath>
#include <cstdint>

namespace cohort::hw::hummer::lm629 {

/// The opcodes.
enum Opcode : std::uint8_t {
  kReset = 0x00,
  kStt = 0x01,
  kDfh = 0x02,
  kSip = 0x03,
  kUdf = 0x04,
  kPort8 = 0x05,
  kPort12 = 0x06,
  kRddv = 0x07,
  kRddp = 0x08,
  kRdip = 0x09,
  kRdrp = 0x0A,
  kRdrv = 0x0B,
  kRdsigs = 0x0C,
  kRdsum = 0x0D,
  kLpes = 0x1A,
  kLpei = 0x1B,
  kMski = 0x1C,
  kRsti = 0x1D,
  kLfil = 0x1E,
  kLtrj = 0x1F,
  kSbpa = 0x20,
  kSbpr = 0x21,
};

/// The status byte's bits.
enum Status : std::uint8_t {
  kStatusMotorOff = 0x80,
  kStatusBreakpoint = 0x40,
  kStatusPositionError = 0x20,
  kStatusWrapAround = 0x10,
  kStatusIndex = 0x08,
  kStatusTrajectoryComplete = 0x04,
  kStatusCommandError = 0x02,
  kStatusBusy = 0x01,
};

/// LFIL's control word: bits 3..0 say which words follow (in this order); the high
/// byte is the derivative sampling interval less one, in samples.
enum FilterBits : std::uint16_t {
  kLoadKp = 0x0008,
  kLoadKi = 0x0004,
  kLoadKd = 0x0002,
  kLoadIl = 0x0001,
};

/// LTRJ's control word: which of acceleration, velocity, position follow (in that
/// order, 32 bits each) and how the trajectory runs.
enum TrajectoryBits : std::uint16_t {
  kForward = 0x1000,
  kVelocityMode = 0x0800,
  kStopSmoothly = 0x0400,
  kStopAbruptly = 0x0200,
  kMotorOff = 0x0100,
  kLoadAcceleration = 0x0020,
  kAccelerationRelative = 0x0010,
  kLoadVelocity = 0x0008,
  kVelocityRelative = 0x0004,
  kLoadPosition = 0x0002,
  kPositionRelative = 0x0001,
};

/// The chip's sample period at 8 MHz: 2048 clocks, s.
inline constexpr double kSamplePeriodS = 2048.0 / 8.0e6;
/// The largest velocity and acceleration words (16-bit fraction).
inline constexpr std::uint32_t kMaxVelocityWord = 0x3FFFFFFF;
/// The largest gain, integration limit and position-error threshold word.
inline constexpr std::uint16_t kMaxWord = 32767;
/// The filter's output at full drive (the 12-bit DAC's largest magnitude; the LM629's
/// PWM scales to it).
inline constexpr double kFullDrive = 2047.0;

/// A velocity in counts/s as the chip's word (counts per sample, 16-bit fraction),
/// clamped to what the chip takes.
inline std::uint32_t velocity_word(double counts_per_s) {
  const double word = std::fabs(counts_per_s) * kSamplePeriodS * 65536.0;
  return word >= kMaxVelocityWord ? kMaxVelocityWord : static_cast<std::uint32_t>(std::lround(word));
}

/// An acceleration in counts/s^2 as the chip's word (counts per sample^2, 16-bit
/// fraction), at least 1, clamped to what the chip takes.
inline std::uint32_t acceleration_word(double counts_per_s2) {
  const double word = std::fabs(counts_per_s2) * kSamplePeriodS * kSamplePeriodS * 65536.0;
  if (word >= kMaxVelocityWord) return kMaxVelocityWord;
  return word < 1.0 ? 1u : static_cast<std::uint32_t>(std::lround(word));
}

/// The samples RDRV's real velocity is counted over: it reads the counts moved in the
/// last kVelocityWindowSamples samples (Cohort's reading of the 16-bit word).
inline constexpr int kVelocityWindowSamples = 16;

}  // namespace cohort::hw::hummer::lm629
