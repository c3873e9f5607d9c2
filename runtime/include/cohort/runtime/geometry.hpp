#pragma once
/// Plane geometry shared by every behavior: vectors, poses and angles.
/// Frames: the world frame has x east, y north, angles counter-clockwise from +x
/// (radians). Sensor readings are robot-centred and world-aligned: an offset is the
/// vector from the robot to the thing, with the world's axes.

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace cohort::runtime {

using Vec2 = Eigen::Vector2d;

/// A position and a heading in the world frame.
struct Pose2 {
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
};

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to [-pi, pi).
inline double wrap_angle(double angle_rad) {
  if (!std::isfinite(angle_rad)) return 0.0;
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Unit vector at `angle_rad`.
inline Vec2 unit_vector(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

/// Rotates `v` counter-clockwise by `angle_rad`.
inline Vec2 rotate(const Vec2& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Direction of `v`; 0 for the zero vector.
inline double direction_of(const Vec2& v) {
  return (v.x() == 0.0 && v.y() == 0.0) ? 0.0 : std::atan2(v.y(), v.x());
}

/// z component of the cross product: > 0 when `b` lies to the left of `a`.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// `v` with its length clipped to `max_length`; the zero vector stays zero.
inline Vec2 clip_length(const Vec2& v, double max_length) {
  const double n = v.norm();
  if (n <= max_length || n == 0.0) return v;
  return v * (max_length / n);
}

/// True when both components are finite.
inline bool is_finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// Linear ramp used by every zoned behavior: 0 at or inside `inner`, 1 at or beyond
/// `outer`, linear between. Precondition: inner < outer.
inline double zone_ramp(double distance, double inner, double outer) {
  if (distance <= inner) return 0.0;
  if (distance >= outer) return 1.0;
  return (distance - inner) / (outer - inner);
}

}  // namespace cohort::runtime
