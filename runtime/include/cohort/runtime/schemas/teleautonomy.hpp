#pragma once
/// teleautonomy: the operator as one of the robot's behaviors (report, section 3).
/// The console's joystick vector, summed with the other schemas by its gain.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"

namespace cohort::runtime {

/// The joystick vector (length clipped to 1) while the operator holds it, else zero.
/// A non-finite vector from the link is treated as released.
inline Vec2 teleautonomy(const Teleautonomy& input) {
  if (!input.active || !is_finite(input.vector)) return Vec2::Zero();
  return clip_length(input.vector, 1.0);
}

}  // namespace cohort::runtime
