#pragma once
// Hand-made world states and sensor set-ups for the sensor tests.

#include "cohort/sim/sensors/sensors.hpp"

#include <bit>
#include <cstdint>
#include <vector>

namespace sensors_test {

using namespace cohort::sim;
using cohort::runtime::Perception;

inline RobotBody robot(std::int32_t id, Vec2 position, double heading_rad = 0.0, double speed_mps = 0.0) {
  RobotBody b;
  b.id = id;
  b.pose.position_m = position;
  b.pose.heading_rad = heading_rad;
  b.speed_mps = speed_mps;
  b.velocity_mps = speed_mps * cohort::runtime::unit_vector(heading_rad);
  return b;
}

inline WorldObject object(std::int32_t id, const char* kind, const char* colour, Vec2 position, double radius_m) {
  WorldObject o;
  o.id = id;
  o.kind = kind;
  o.colour = colour;
  o.position_m = position;
  o.radius_m = radius_m;
  return o;
}

inline RobotSensorSetup setup(std::int32_t id, const SensorConfig& sensor = {}, std::int32_t unit = -1) {
  RobotSensorSetup s;
  s.robot_id = id;
  s.unit_id = unit;
  s.sensor = sensor;
  return s;
}

inline SensorsConfig rate(double hz) {
  SensorsConfig c;
  c.update_rate_hz = hz;
  return c;
}

// Bitwise equality of doubles (so -0 != 0 and equal NaNs match).
inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
inline bool same_bits(const Vec2& a, const Vec2& b) { return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()); }

// Every sensed field, bit for bit.
inline bool same_perception(const Perception& a, const Perception& b) {
  if (!same_bits(a.time_s, b.time_s) || a.robot_id != b.robot_id || !same_bits(a.pose.position_m, b.pose.position_m) ||
      !same_bits(a.pose.heading_rad, b.pose.heading_rad) || !same_bits(a.speed_mps, b.speed_mps) ||
      !same_bits(a.steer_rad, b.steer_rad) || a.holding_object_id != b.holding_object_id ||
      !(a.holding_kind == b.holding_kind))
    return false;
  if (a.obstacles.size() != b.obstacles.size() || a.obstacles.dropped() != b.obstacles.dropped()) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    if (!same_bits(a.obstacles[i].offset_m, b.obstacles[i].offset_m) ||
        !same_bits(a.obstacles[i].radius_m, b.obstacles[i].radius_m))
      return false;
  if (a.teammates.size() != b.teammates.size() || a.teammates.dropped() != b.teammates.dropped()) return false;
  for (std::size_t i = 0; i < a.teammates.size(); ++i) {
    const auto &x = a.teammates[i], &y = b.teammates[i];
    if (x.id != y.id || !same_bits(x.offset_m, y.offset_m) || !same_bits(x.heading_rad, y.heading_rad) ||
        !same_bits(x.speed_mps, y.speed_mps) || !same_bits(x.age_s, y.age_s))
      return false;
  }
  if (a.objects.size() != b.objects.size() || a.objects.dropped() != b.objects.dropped()) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const auto &x = a.objects[i], &y = b.objects[i];
    if (x.id != y.id || !(x.kind == y.kind) || !(x.colour == y.colour) || !same_bits(x.offset_m, y.offset_m) ||
        !same_bits(x.radius_m, y.radius_m))
      return false;
  }
  return true;
}

}  // namespace sensors_test
