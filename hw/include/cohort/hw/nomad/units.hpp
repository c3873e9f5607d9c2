#pragma once
/// The Nomad's units and SI: the one place they are converted (the driver's and the
/// emulator's edge). Positions 1/10 inch, angles 1/10 degree, velocities 1/10 in/s and
/// 1/10 deg/s, sonar ranges whole inches.

#include "cohort/runtime/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cohort::hw::nomad {

inline constexpr double kMetresPerInch = 0.0254;
inline constexpr double kMetresPerTenthInch = kMetresPerInch / 10.0;

inline double tenth_in_to_m(std::int32_t v) { return v * kMetresPerTenthInch; }
inline double tenth_deg_to_rad(std::int32_t v) { return runtime::deg_to_rad(v / 10.0); }
inline double inches_to_m(std::int32_t v) { return v * kMetresPerInch; }

/// Rounded to the nearest unit and clamped to the s16 range (+-32767).
inline std::int32_t m_to_tenth_in(double m) {
  if (!std::isfinite(m)) return 0;
  return static_cast<std::int32_t>(std::lround(std::clamp(m / kMetresPerTenthInch, -32767.0, 32767.0)));
}
inline std::int32_t rad_to_tenth_deg(double rad) {
  if (!std::isfinite(rad)) return 0;
  return static_cast<std::int32_t>(std::lround(std::clamp(runtime::rad_to_deg(rad) * 10.0, -32767.0, 32767.0)));
}
/// An angle as the base reports one: 1/10 degree in 0..3599.
inline std::int32_t rad_to_tenth_deg_0_3599(double rad) {
  if (!std::isfinite(rad)) return 0;
  long v = std::lround(runtime::rad_to_deg(rad) * 10.0) % 3600;
  if (v < 0) v += 3600;
  return static_cast<std::int32_t>(v);
}

}  // namespace cohort::hw::nomad
