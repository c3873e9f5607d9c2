#pragma once
/// The Hummer's PC104 stack as Cohort wires it (report, section 5.2.1; the ports and
/// scales are Cohort's): where each board answers on the register bus, and what its
/// counts mean. Shared by the Hummer classes and the emulator, and by nothing else.

#include <cstdint>

namespace cohort::hw::hummer::stack {

/// The LM629 boards' command ports (data at + 1).
inline constexpr std::uint16_t kBrakePort = 0x300;
inline constexpr std::uint16_t kSteerPort = 0x304;
inline constexpr std::uint16_t kThrottlePort = 0x308;

/// The counter and A/D board: offsets 0..3 the distance counter (32 bits, low byte
/// first; reading offset 0 latches all four), offset 4 the A/D (a write selects a
/// channel and starts a conversion; a read's bit 7 says it is done), 5 and 6 its
/// 12-bit result, low byte then high nibble.
inline constexpr std::uint16_t kCounterPort = 0x310;
inline constexpr std::uint16_t kCounterPortCount = 8;
inline constexpr std::uint16_t kCounterDistance = 0;
inline constexpr std::uint16_t kCounterAdControl = 4;
inline constexpr std::uint16_t kCounterAdLow = 5;
inline constexpr std::uint16_t kCounterAdHigh = 6;
inline constexpr std::uint8_t kAdDone = 0x80;
/// The A/D reads 0..10 V in 12 bits.
inline constexpr double kAdFullScaleV = 10.0;
inline constexpr int kAdFullScaleCounts = 4095;
/// The A/D channels: the throttle position indicator (TPI, unused by the classes, as
/// in the report; the Hummer body checks the actuators by it), the brake potentiometer
/// (likewise), and the compass's sine and cosine outputs (5 V + 4 V x sin / cos of the
/// compass heading).
inline constexpr int kAdThrottlePosition = 0;
inline constexpr int kAdBrakePotentiometer = 1;
inline constexpr int kAdCompassSine = 2;
inline constexpr int kAdCompassCosine = 3;
/// The emergency stop's loop on an A/D channel: the loop closed (run) reads 5 V; the
/// e-stop button or its radio receiver opens it, and so does a broken wire (below the
/// threshold: stop).
inline constexpr int kAdEmergencyStop = 4;
inline constexpr double kEmergencyStopRunV = 5.0;
inline constexpr double kEmergencyStopThresholdV = 2.5;
inline constexpr double kCompassCentreV = 5.0;
inline constexpr double kCompassAmplitudeV = 4.0;
/// The TPI and the brake potentiometer: this at 0 (closed, released), plus the span at 1
/// (fully open, the pedal down).
inline constexpr double kPositionSensorZeroV = 0.5;
inline constexpr double kPositionSensorSpanV = 4.0;

/// The distance pickup on the transmission's output shaft, after the cruise-control
/// module's filter: pulses per metre travelled.
inline constexpr double kDistancePulsesPerM = 70.0;

/// The brake's encoder: released at 0, the pedal fully down at this many counts.
inline constexpr std::int32_t kBrakeFullCounts = 4000;
/// The steering's encoder: counts per degree of the front wheels (0 straight ahead,
/// + left), and the wheels' limit either way.
inline constexpr double kSteerCountsPerDeg = 100.0;
inline constexpr double kSteerMaxDeg = 32.0;
/// The throttle servo at full drive: closed to fully open in this long.
inline constexpr double kThrottleFullTravelS = 2.0;

/// 1 mph in m/s.
inline constexpr double kMpsPerMph = 0.44704;

}  // namespace cohort::hw::hummer::stack
