// Vehicle models: limits hit exactly, acceleration limits, Ackermann geometry, the
// Steer class's 1 mph rule and the Speed class's throttle and brake.
#include "cohort/sim/world/ackermann_model.hpp"
#include "cohort/sim/world/holonomic_model.hpp"
#include "cohort/sim/world/synchro_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using cohort::runtime::Command;
using cohort::runtime::CommandMode;
using cohort::runtime::deg_to_rad;
using cohort::runtime::kPi;
using cohort::runtime::Vec2;
using namespace cohort::sim;

namespace {

constexpr double kDt = 0.05;

Command velocity(double x, double y) {
  Command c;
  c.mode = CommandMode::velocity;
  c.velocity_mps = Vec2(x, y);
  return c;
}

Command steer_speed(double steer_rad, double speed_mps) {
  Command c;
  c.mode = CommandMode::steer_speed;
  c.steer_rad = steer_rad;
  c.speed_mps = speed_mps;
  return c;
}

// Radius of the circle through three points.
double circumradius(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  const double area2 = std::abs(cohort::runtime::cross(b - a, c - a));
  return ab * bc * ca / (2.0 * area2);
}

}  // namespace

// ---------------------------------------------------------------- holonomic

TEST_CASE("holonomic model accelerates by max_accel * dt and stops exactly at max speed") {
  const HolonomicModel model;  // 1 m/s, 1 m/s^2.
  VehicleState s;
  s = model.step(s, velocity(10.0, 0.0), kDt);
  CHECK(s.velocity_mps.x() == 0.05);
  CHECK(s.velocity_mps.y() == 0.0);
  CHECK(s.pose.position_m.x() == 0.05 * kDt);
  int steps = 1;
  while (s.speed_mps < 1.0 && steps < 100) {
    const double before = s.speed_mps;
    s = model.step(s, velocity(10.0, 0.0), kDt);
    CHECK(s.speed_mps - before <= 0.05 + 1e-15);
    ++steps;
  }
  CHECK(s.speed_mps == 1.0);
  CHECK(s.velocity_mps == Vec2(1.0, 0.0));
  CHECK(steps >= 20);
  CHECK(steps <= 21);
  for (int i = 0; i < 10; ++i) s = model.step(s, velocity(10.0, 0.0), kDt);
  CHECK(s.speed_mps == 1.0);
}

TEST_CASE("holonomic model never exceeds max speed on a diagonal command") {
  HolonomicConfig config;
  config.max_speed_mps = 0.8;
  config.max_accel_mps2 = 2.0;
  const HolonomicModel model(config);
  VehicleState s;
  for (int i = 0; i < 60; ++i) {
    s = model.step(s, velocity(7.0, -7.0), kDt);
    CHECK(s.velocity_mps.norm() <= 0.8 * (1.0 + 1e-15));
  }
  CHECK(s.velocity_mps.norm() == Approx(0.8).epsilon(1e-15));
  CHECK(s.pose.heading_rad == Approx(-kPi / 4.0).epsilon(1e-15));
}

TEST_CASE("holonomic model reverses within the acceleration limit, 2 * max_speed / (max_accel * dt) steps") {
  const HolonomicModel model;
  VehicleState s;
  s.velocity_mps = Vec2(1.0, 0.0);
  s.speed_mps = 1.0;
  int steps = 0;
  while (s.velocity_mps.x() > -1.0 && steps < 100) {
    const Vec2 before = s.velocity_mps;
    s = model.step(s, velocity(-1.0, 0.0), kDt);
    CHECK((s.velocity_mps - before).norm() <= 0.05 + 1e-12);
    ++steps;
  }
  CHECK(s.velocity_mps == Vec2(-1.0, 0.0));
  CHECK(steps >= 40);
  CHECK(steps <= 41);
}

TEST_CASE("holonomic heading follows the direction of motion and holds once stopped") {
  const HolonomicModel model;
  VehicleState s;
  for (int i = 0; i < 30; ++i) s = model.step(s, velocity(0.0, 1.0), kDt);
  CHECK(s.pose.heading_rad == kPi / 2.0);
  for (int i = 0; i < 30; ++i) s = model.step(s, velocity(0.0, 0.0), kDt);
  CHECK(s.speed_mps == 0.0);
  CHECK(s.pose.heading_rad == kPi / 2.0);
}

TEST_CASE("holonomic model in steer-speed mode drives toward heading + steer") {
  const HolonomicModel model;
  VehicleState s;
  s.pose.heading_rad = kPi / 2.0;
  for (int i = 0; i < 40; ++i) s = model.step(s, steer_speed(0.0, 0.5), kDt);
  CHECK(s.velocity_mps.y() == 0.5);
  CHECK(std::abs(s.velocity_mps.x()) < 1e-15);
  // A steer to the left turns it left, step after step, as it would a car.
  const VehicleState next = model.step(s, steer_speed(0.2, 0.5), kDt);
  CHECK(next.pose.heading_rad > kPi / 2.0);
  CHECK(next.velocity_mps.x() < 0.0);
}

TEST_CASE("holonomic model takes a non-finite command as stop") {
  const HolonomicModel model;
  VehicleState s;
  s.velocity_mps = Vec2(0.5, 0.0);
  s = model.step(s, velocity(std::nan(""), 1.0), kDt);
  CHECK(s.velocity_mps.x() == Approx(0.45).epsilon(1e-15));
  CHECK(s.velocity_mps.y() == 0.0);
}

// ---------------------------------------------------------------- synchro

TEST_CASE("synchro model turns at up to max_turn_rate, reached exactly, and settles on the direction") {
  const SynchroModel model;  // 45 deg/s, 90 deg/s^2.
  const double max_rate = deg_to_rad(45.0);
  const double max_rate_change = deg_to_rad(90.0) * kDt;
  const double max_overshoot = deg_to_rad(90.0) * kDt * kDt / 8.0;
  VehicleState s;
  bool reached_max = false;
  for (int i = 0; i < 80; ++i) {
    const VehicleState before = s;
    s = model.step(s, velocity(0.0, 0.6), kDt);
    CHECK(std::abs(s.turn_rate_rad_s) <= max_rate);
    CHECK(std::abs(s.turn_rate_rad_s - before.turn_rate_rad_s) <= max_rate_change + 1e-15);
    CHECK(s.pose.heading_rad <= kPi / 2.0 + max_overshoot + 1e-12);
    reached_max = reached_max || s.turn_rate_rad_s == max_rate;
  }
  CHECK(reached_max);
  CHECK(s.pose.heading_rad == Approx(kPi / 2.0).margin(1e-12));
  CHECK(s.turn_rate_rad_s == Approx(0.0).margin(1e-9));
}

TEST_CASE("synchro model drives at the commanded speed times cos of the remaining heading error") {
  SynchroConfig config;
  config.max_accel_mps2 = 1000.0;  // Speed follows its target within one step.
  const SynchroModel model(config);
  VehicleState s;
  const VehicleState next = model.step(s, velocity(0.3, 0.3 * std::sqrt(3.0)), kDt);  // 60 deg left, 0.6 m/s.
  const double heading = next.pose.heading_rad;
  CHECK(heading == Approx(deg_to_rad(90.0) * kDt * kDt).epsilon(1e-12));  // One step of turn acceleration.
  CHECK(next.speed_mps == Approx(0.6 * std::cos(kPi / 3.0 - heading)).epsilon(1e-12));
  CHECK(next.velocity_mps.x() == Approx(next.speed_mps * std::cos(heading)).epsilon(1e-12));
}

TEST_CASE("synchro model does not drive while the commanded direction is more than 90 degrees off") {
  SynchroConfig config;
  config.max_accel_mps2 = 1000.0;
  const SynchroModel model(config);
  VehicleState s;
  s = model.step(s, velocity(-0.5, 0.01), kDt);
  CHECK(s.speed_mps == 0.0);
  CHECK(s.pose.position_m == Vec2::Zero());
}

TEST_CASE("synchro model accelerates by max_accel * dt to exactly max speed") {
  const SynchroModel model;  // 0.6 m/s, 0.5 m/s^2.
  VehicleState s;
  s = model.step(s, velocity(2.0, 0.0), kDt);
  CHECK(s.speed_mps == 0.025);
  for (int i = 0; i < 30; ++i) s = model.step(s, velocity(2.0, 0.0), kDt);
  CHECK(s.speed_mps == 0.6);
  CHECK(s.pose.heading_rad == 0.0);
}

// ---------------------------------------------------------------- ackermann

TEST_CASE("ackermann turning radius is wheelbase / tan(steer) at steady state") {
  const AckermannModel model;
  VehicleState s;
  s.speed_mps = 3.0;
  const double steer = 0.3;
  for (int i = 0; i < 1200; ++i) s = model.step(s, steer_speed(steer, 3.0), kDt);
  REQUIRE(s.steer_rad == steer);
  CHECK(s.speed_mps == Approx(3.0).margin(0.01));
  const Vec2 a = s.pose.position_m;
  for (int i = 0; i < 20; ++i) s = model.step(s, steer_speed(steer, 3.0), kDt);
  const Vec2 b = s.pose.position_m;
  for (int i = 0; i < 20; ++i) s = model.step(s, steer_speed(steer, 3.0), kDt);
  const Vec2 c = s.pose.position_m;
  CHECK(circumradius(a, b, c) == Approx(3.3 / std::tan(steer)).epsilon(1e-9));
  CHECK(s.turn_rate_rad_s == Approx(s.speed_mps * std::tan(steer) / 3.3).epsilon(1e-12));
}

TEST_CASE("ackermann front-wheel angle slews at the steering rate and stops exactly at +-32 degrees") {
  const AckermannModel model;
  const double limit = deg_to_rad(32.0);
  const double per_step = deg_to_rad(20.0) * kDt;
  for (const double sign : {1.0, -1.0}) {
    VehicleState s;
    s.speed_mps = 2.0;
    int steps = 0;
    while (std::abs(s.steer_rad) < limit && steps < 100) {
      const double before = s.steer_rad;
      s = model.step(s, steer_speed(sign * 1.0, 2.0), kDt);
      CHECK(std::abs(s.steer_rad - before) <= per_step + 1e-15);
      ++steps;
    }
    CHECK(s.steer_rad == sign * limit);
    CHECK(steps >= 32);  // 32 degrees at 1 degree per step (33 if rounding leaves a sliver).
    CHECK(steps <= 33);
    s = model.step(s, steer_speed(sign * 1.0, 2.0), kDt);
    CHECK(s.steer_rad == sign * limit);
  }
}

TEST_CASE("ackermann does not turn its wheels at or below 1 mph") {
  const AckermannModel model;
  VehicleState s;
  s.speed_mps = kOneMphMps;
  CHECK(model.step(s, steer_speed(0.5, kOneMphMps), kDt).steer_rad == 0.0);
  s.speed_mps = 0.0;
  CHECK(model.step(s, steer_speed(0.5, 2.0), kDt).steer_rad == 0.0);
  s.speed_mps = kOneMphMps + 1e-9;
  CHECK(model.step(s, steer_speed(0.5, kOneMphMps), kDt).steer_rad == deg_to_rad(20.0) * kDt);
}

TEST_CASE("ackermann starting from rest keeps its wheels straight until it passes 1 mph") {
  const AckermannModel model;
  VehicleState s;
  for (int i = 0; i < 400; ++i) {
    const VehicleState before = s;
    s = model.step(s, steer_speed(0.4, 3.0), kDt);
    if (before.speed_mps <= kOneMphMps) CHECK(s.steer_rad == 0.0);
  }
  CHECK(s.steer_rad == 0.4);
  CHECK(s.speed_mps > kOneMphMps);
}

TEST_CASE("ackermann throttle takes it to the wanted speed and holds it with the drag-balancing throttle") {
  const AckermannModel model;
  VehicleState s;
  for (int i = 0; i < 1200; ++i) {
    s = model.step(s, steer_speed(0.0, 5.0), kDt);
    CHECK(s.brake == 0.0);
    CHECK(s.speed_mps <= 5.0 + 0.5);
  }
  CHECK(s.speed_mps == Approx(5.0).margin(0.01));
  CHECK(s.throttle == Approx(0.05 * 5.0 / 1.5).margin(0.005));
  CHECK(s.pose.position_m.y() == 0.0);
  CHECK(s.pose.heading_rad == 0.0);
}

TEST_CASE("ackermann eases off the throttle before braking when a lower speed is wanted") {
  const AckermannModel model;
  VehicleState s;
  for (int i = 0; i < 1200; ++i) s = model.step(s, steer_speed(0.0, 8.0), kDt);
  bool braked = false;
  for (int i = 0; i < 1200; ++i) {
    const VehicleState before = s;
    s = model.step(s, steer_speed(0.0, 2.0), kDt);
    if (s.brake > 0.0) {
      CHECK(s.throttle == 0.0);
      braked = true;
    }
    CHECK(s.speed_mps <= before.speed_mps + 1e-12);
    if (s.speed_mps <= 2.0 + 0.5) break;
  }
  CHECK(braked);
  for (int i = 0; i < 1200; ++i) s = model.step(s, steer_speed(0.0, 2.0), kDt);
  CHECK(s.brake == 0.0);
  CHECK(s.speed_mps == Approx(2.0).margin(0.01));
}

TEST_CASE("ackermann brakes to a steady stop on speed 0 and never rolls back") {
  const AckermannModel model;
  VehicleState s;
  for (int i = 0; i < 1200; ++i) s = model.step(s, steer_speed(0.0, 5.0), kDt);
  REQUIRE(s.speed_mps == Approx(5.0).margin(0.01));
  int steps = 0;
  while (s.speed_mps > 0.0 && steps < 1000) {
    const VehicleState before = s;
    s = model.step(s, steer_speed(0.0, 0.0), kDt);
    CHECK(s.throttle == 0.0);
    CHECK(s.speed_mps < before.speed_mps);
    CHECK(s.brake <= 0.5);
    ++steps;
  }
  // Brake ramps to 0.5 over 1 s (3 m/s^2 of 6), plus drag: a stop from 5 m/s takes ~2 s.
  CHECK(steps * kDt > 1.5);
  CHECK(steps * kDt < 2.5);
  const Vec2 stopped_at = s.pose.position_m;
  for (int i = 0; i < 100; ++i) s = model.step(s, steer_speed(0.0, 0.0), kDt);
  CHECK(s.speed_mps == 0.0);
  CHECK(s.brake == 0.5);
  CHECK(s.pose.position_m == stopped_at);
}

TEST_CASE("ackermann commanded speed is clipped to max_speed_mps") {
  AckermannConfig config;
  config.max_speed_mps = 4.0;
  const AckermannModel model(config);
  VehicleState s;
  for (int i = 0; i < 1200; ++i) {
    s = model.step(s, steer_speed(0.0, 100.0), kDt);
    CHECK(s.speed_mps <= 4.0);
  }
  CHECK(s.speed_mps == Approx(4.0).margin(0.01));
  CHECK(s.throttle == Approx(0.05 * 4.0 / 1.5).margin(0.005));
}

TEST_CASE("ackermann given a velocity command steers toward its direction at its speed") {
  const AckermannModel model;
  VehicleState s;
  s = model.step(s, velocity(0.0, 3.0), kDt);
  CHECK(s.steer_rad == 0.0);  // At rest: no steering yet.
  for (int i = 0; i < 40; ++i) s = model.step(s, velocity(0.0, 3.0), kDt);
  CHECK(s.steer_rad > 0.0);  // Left, toward +y.
  for (int i = 0; i < 1200; ++i) s = model.step(s, velocity(0.0, 3.0), kDt);
  CHECK(s.pose.heading_rad == Approx(kPi / 2.0).margin(0.01));
  CHECK(s.speed_mps == Approx(3.0).margin(0.01));
  CHECK(std::abs(s.steer_rad) < 0.01);
}

// ---------------------------------------------------------------- configs

TEST_CASE("vehicle configs refuse bad values with messages naming the parameter") {
  std::string error;
  CHECK(validate(HolonomicConfig{}, &error));
  CHECK(validate(SynchroConfig{}, &error));
  CHECK(validate(AckermannConfig{}, &error));

  HolonomicConfig h;
  h.max_speed_mps = 0.0;
  CHECK_FALSE(validate(h, &error));
  CHECK(error == "holonomic.max_speed_mps = 0: must be > 0");
  h = {};
  h.heading_min_speed_mps = -0.5;
  CHECK_FALSE(validate(h, &error));
  CHECK(error == "holonomic.heading_min_speed_mps = -0.5: must be >= 0");

  SynchroConfig sy;
  sy.max_turn_rate_rad_s = -1.0;
  CHECK_FALSE(validate(sy, &error));
  CHECK(error == "synchro.max_turn_rate_rad_s = -1: must be > 0");
  sy = {};
  sy.max_accel_mps2 = std::nan("");
  CHECK_FALSE(validate(sy, &error));
  CHECK(error == "synchro.max_accel_mps2 = nan: must be > 0");

  AckermannConfig a;
  a.max_steer_rad = 2.0;
  CHECK_FALSE(validate(a, &error));
  CHECK(error == "ackermann.max_steer_rad = 2: must be in (0, 1.5708)");
  a = {};
  a.stop_brake = 0.0;
  CHECK_FALSE(validate(a, &error));
  CHECK(error == "ackermann.stop_brake = 0: must be in (0, 1]");
  a = {};
  a.max_speed_mps = 40.0;
  CHECK_FALSE(validate(a, &error));
  CHECK(error ==
        "ackermann.max_speed_mps = 40: must be below throttle_accel_mps2 / drag_per_s (30), the top speed at full "
        "throttle");
  a.drag_per_s = 0.0;
  CHECK(validate(a, &error));
  a = {};
  a.wheelbase_m = -3.3;
  CHECK_FALSE(validate(a, &error));
  CHECK(error == "ackermann.wheelbase_m = -3.3: must be > 0");
}
