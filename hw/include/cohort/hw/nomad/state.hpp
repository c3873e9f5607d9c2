#pragma once
/// The State package of the Nomad 150's (and Scout's) fixed sensor mask, in the
/// protocol's own units: what every motion and configuration reply carries.
/// Payload, in order: 16 sonar bytes (whole inches, 0-255), 3 bumper bytes, x, y,
/// steering and turret angles (s16), translation, steering and turret velocities (s16),
/// the compass (s16), the motor-status byte, the clock (4 bytes, ms) and 2 voltage
/// bytes: kStateBytes in all.

#include "cohort/hw/nomad/packet.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace cohort::hw::nomad {

inline constexpr std::size_t kSonarCount = 16;
inline constexpr std::size_t kBumperBytes = 3;
inline constexpr std::size_t kStateBytes = kSonarCount + kBumperBytes + 8 * 2 + 1 + 4 + 2;

/// Bits of State::motor_status (Cohort's reading: a bit set while that motor is on).
inline constexpr std::uint8_t kMotorTranslation = 0x01;
inline constexpr std::uint8_t kMotorSteering = 0x02;
inline constexpr std::uint8_t kMotorTurret = 0x04;

struct State {
  std::array<std::uint8_t, kSonarCount> sonar_in{};      ///< Range of each sonar, whole inches; 255: no echo.
  std::array<std::uint8_t, kBumperBytes> bumpers{};      ///< Bit i of the 24 (little-endian): bumper i pressed.
  std::int32_t x_tenth_in = 0;                           ///< Odometry, 1/10 inch.
  std::int32_t y_tenth_in = 0;
  std::int32_t steer_tenth_deg = 0;                      ///< Steering angle, 1/10 degree, 0..3599.
  std::int32_t turret_tenth_deg = 0;                     ///< Turret angle, 1/10 degree, 0..3599.
  std::int32_t translation_tenth_in_s = 0;               ///< Velocities, 1/10 in/s and 1/10 deg/s.
  std::int32_t steer_tenth_deg_s = 0;
  std::int32_t turret_tenth_deg_s = 0;
  std::int32_t compass_tenth_deg = 0;                    ///< Compass heading, 1/10 degree, 0..3599.
  std::uint8_t motor_status = 0;                         ///< kMotor* bits.
  std::uint32_t clock_ms = 0;                            ///< The base's clock since power-up, ms.
  std::array<std::uint8_t, 2> voltage_tenth_v{};         ///< CPU and motor batteries, 1/10 V.

  /// Whether bumper `i` (0..23) is pressed.
  bool bumper(std::size_t i) const { return i < 24 && (bumpers[i / 8] >> (i % 8) & 1) != 0; }
};

/// Reads a State payload; false unless it is exactly kStateBytes long.
bool decode_state(std::span<const std::uint8_t> payload, State* out);
/// Writes `state` as a payload (values out of s16 range are clamped).
void encode_state(const State& state, PayloadWriter& out);

}  // namespace cohort::hw::nomad
