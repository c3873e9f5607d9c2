// maintain-formation-speed and maintain-formation-steer (report, section 2.4.1).
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/ugv/maintain_formation_speed.hpp"
#include "cohort/runtime/ugv/maintain_formation_steer.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cohort::runtime;
using namespace cohort::runtime::ugv;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Controlled zone 10..30 m, gain 2 m/s, max speed 20 m/s; robot at the origin doing 5 m/s.
const FormationSpeedConfig kSpeed{10.0, 30.0, 2.0};
constexpr double kMaxSpeed = 20.0;

FormationSpeedResult speed_with_station_ahead(double along_m, double robot_speed_mps = 5.0) {
  FormationSpeedInput in;
  in.robot = Pose2{Vec2(0, 0), 0.3};  // the robot's own heading plays no part
  in.robot_speed_mps = robot_speed_mps;
  in.formation_position_m = Vec2(along_m, 0.0);
  in.formation_heading_rad = 0.0;
  return maintain_formation_speed(kSpeed, in, kMaxSpeed);
}

// Lateral zones 2..10 m; formation moving east along the x axis through Fpos = 0.
const FormationSteerConfig kSteer{2.0, 10.0, 0.05, 1.5, 0.08};
constexpr double kWideLimit = 1.5;  // rad: wide enough that no steer below is clipped

FormationSteerResult steer_at(const Vec2& robot_m, double heading_rad, double limit_rad = kWideLimit,
                              double formation_heading_rad = 0.0, double formation_speed_mps = 1.0) {
  FormationSteerInput in;
  in.robot = Pose2{robot_m, heading_rad};
  in.formation_position_m = Vec2(0, 0);
  in.formation_heading_rad = formation_heading_rad;
  in.formation_speed_mps = formation_speed_mps;
  return maintain_formation_steer(kSteer, in, limit_rad);
}

}  // namespace

TEST_CASE("formation speed slows by half the gain 20 m ahead in a 10..30 m controlled zone") {
  const FormationSpeedResult r = speed_with_station_ahead(-20.0);
  CHECK(r.along_axis_m == -20.0);
  CHECK(r.delta_speed == -0.5);
  CHECK(r.speed_vote_mps == 5.0 - 0.5 * 2.0);
  CHECK(r.input_valid);
  const FormationSpeedResult behind = speed_with_station_ahead(20.0);
  CHECK(behind.delta_speed == 0.5);
  CHECK(behind.speed_vote_mps == 6.0);
}

TEST_CASE("formation speed keeps the current speed in the dead zone, up to its edge") {
  CHECK(speed_with_station_ahead(0.0).delta_speed == 0.0);
  CHECK(speed_with_station_ahead(0.0).speed_vote_mps == 5.0);
  CHECK(speed_with_station_ahead(9.999).delta_speed == 0.0);
  CHECK(speed_with_station_ahead(-9.999).delta_speed == 0.0);
  CHECK(speed_with_station_ahead(10.0).delta_speed == 0.0);
  CHECK(speed_with_station_ahead(-10.0).delta_speed == 0.0);
  CHECK(speed_with_station_ahead(10.0).speed_vote_mps == 5.0);
  // Just into the controlled zone: 0.001 m of its 20 m.
  CHECK(speed_with_station_ahead(10.001).delta_speed == Approx(0.001 / 20.0).epsilon(1e-9));
  CHECK(speed_with_station_ahead(10.001).speed_vote_mps == Approx(5.0 + 2.0 * 0.001 / 20.0).epsilon(1e-12));
  CHECK(speed_with_station_ahead(-10.001).delta_speed == Approx(-0.001 / 20.0).epsilon(1e-9));
}

TEST_CASE("formation speed correction is full at and beyond the controlled zone's outer edge") {
  CHECK(speed_with_station_ahead(29.999).delta_speed == Approx(19.999 / 20.0).epsilon(1e-12));
  CHECK(speed_with_station_ahead(30.0).delta_speed == 1.0);
  CHECK(speed_with_station_ahead(30.001).delta_speed == 1.0);
  CHECK(speed_with_station_ahead(30.0).speed_vote_mps == 7.0);
  CHECK(speed_with_station_ahead(-29.999).delta_speed == Approx(-19.999 / 20.0).epsilon(1e-12));
  CHECK(speed_with_station_ahead(-30.0).delta_speed == -1.0);
  CHECK(speed_with_station_ahead(-30.001).delta_speed == -1.0);
  CHECK(speed_with_station_ahead(-500.0).speed_vote_mps == 3.0);
  CHECK(speed_with_station_ahead(500.0).speed_vote_mps == 7.0);
}

TEST_CASE("formation speed vote is clipped to [0, max speed]") {
  // Ahead in the ballistic zone at 0.5 m/s: 0.5 - 2 = -1.5, voted as 0.
  CHECK(speed_with_station_ahead(-100.0, 0.5).speed_vote_mps == 0.0);
  CHECK(speed_with_station_ahead(-100.0, 0.5).delta_speed == -1.0);
  // Behind at 19.5 m/s: 21.5, voted as the 20 m/s limit.
  CHECK(speed_with_station_ahead(100.0, 19.5).speed_vote_mps == kMaxSpeed);
  CHECK(speed_with_station_ahead(100.0, 18.0).speed_vote_mps == kMaxSpeed);
  CHECK(speed_with_station_ahead(100.0, 17.5).speed_vote_mps == 19.5);
}

TEST_CASE("formation speed measures fore-aft along the formation's heading only") {
  FormationSpeedInput in;
  in.robot = Pose2{Vec2(3, -4), 0.0};
  in.robot_speed_mps = 5.0;
  in.formation_heading_rad = kPi / 2.0;             // moving north
  in.formation_position_m = Vec2(3 + 7.0, -4 + 20);  // 20 m ahead along the axis, 7 m to the side
  const FormationSpeedResult r = maintain_formation_speed(kSpeed, in, kMaxSpeed);
  CHECK(r.along_axis_m == Approx(20.0).epsilon(1e-12));
  CHECK(r.delta_speed == Approx(0.5).epsilon(1e-12));
  CHECK(r.speed_vote_mps == Approx(6.0).epsilon(1e-12));
}

TEST_CASE("formation speed can add its correction to the formation's speed instead of the robot's") {
  FormationSpeedConfig config = kSpeed;
  config.base = FormationSpeedBase::formation_speed;
  FormationSpeedInput in;
  in.robot_speed_mps = 5.0;
  in.formation_speed_mps = 3.0;
  in.formation_position_m = Vec2(-20.0, 0);  // 20 m ahead: -0.5
  FormationSpeedResult r = maintain_formation_speed(config, in, kMaxSpeed);
  CHECK(r.delta_speed == -0.5);
  CHECK(r.speed_vote_mps == 3.0 - 0.5 * 2.0);
  // In the dead zone of a stopped formation it votes a stop, where the report's
  // formula would keep the robot's own speed.
  in.formation_speed_mps = 0.0;
  in.formation_position_m = Vec2(4.0, 0);
  CHECK(maintain_formation_speed(config, in, kMaxSpeed).speed_vote_mps == 0.0);
  CHECK(maintain_formation_speed(kSpeed, in, kMaxSpeed).speed_vote_mps == 5.0);
  in.formation_speed_mps = kNaN;
  CHECK_FALSE(maintain_formation_speed(config, in, kMaxSpeed).input_valid);
  CHECK(maintain_formation_speed(kSpeed, in, kMaxSpeed).input_valid);  // Fmag unused by the report's base
}

TEST_CASE("formation speed casts its vote on the speed arbiter under its name") {
  auto arbiter = SpeedArbiter::create({6.5}, nullptr);
  REQUIRE(arbiter);
  FormationSpeedInput in;
  in.robot_speed_mps = 5.0;
  in.formation_position_m = Vec2(20.0, 0);  // behind by 20: 6 m/s
  const FormationSpeedResult r = maintain_formation_speed(kSpeed, in, *arbiter);
  CHECK(r.speed_vote_mps == 6.0);
  in.formation_position_m = Vec2(40.0, 0);  // ballistic: 7, clipped to the arbiter's 6.5
  CHECK(maintain_formation_speed(kSpeed, in, *arbiter).speed_vote_mps == 6.5);
  const SpeedDecision d = arbiter->decide();
  CHECK(d.speed_mps == 6.0);
  CHECK(d.winner.view() == "maintain_formation_speed");
}

TEST_CASE("formation speed votes a stop for non-finite input") {
  FormationSpeedInput in;
  in.robot_speed_mps = 5.0;
  in.formation_position_m = Vec2(kNaN, 0);
  const FormationSpeedResult r = maintain_formation_speed(kSpeed, in, kMaxSpeed);
  CHECK_FALSE(r.input_valid);
  CHECK(r.speed_vote_mps == 0.0);
  CHECK(r.delta_speed == 0.0);
  in.formation_position_m = Vec2(1, 0);
  in.robot_speed_mps = kNaN;
  CHECK(maintain_formation_speed(kSpeed, in, kMaxSpeed).speed_vote_mps == 0.0);
  CHECK(formation_delta_speed(kSpeed, kNaN) == 0.0);
}

TEST_CASE("formation steer: left of the axis gives a positive correction and a heading right of Fdir") {
  // 6 m left: (6 - 2) / 8 of 90 degrees.
  const FormationSteerResult r = steer_at(Vec2(-5, 6), 0.0);
  CHECK(r.lateral_offset_m == 6.0);
  CHECK(r.heading_correction_rad == Approx(deg_to_rad(45.0)).epsilon(1e-12));
  CHECK(r.desired_heading_rad == Approx(deg_to_rad(-45.0)).epsilon(1e-12));
  CHECK(r.steer_rad == Approx(deg_to_rad(-45.0)).epsilon(1e-12));  // negative = right turn
  CHECK_FALSE(r.formation_stopped);
  CHECK(r.input_valid);
  const FormationSteerResult right = steer_at(Vec2(-5, -6), 0.0);
  CHECK(right.lateral_offset_m == -6.0);
  CHECK(right.heading_correction_rad == Approx(deg_to_rad(-45.0)).epsilon(1e-12));
  CHECK(right.steer_rad == Approx(deg_to_rad(45.0)).epsilon(1e-12));  // left turn
}

TEST_CASE("formation steer uses the axis line, ahead of Fpos as well as behind") {
  const FormationSteerResult r = steer_at(Vec2(25, 6), 0.0);
  CHECK(r.lateral_offset_m == 6.0);
  CHECK(r.steer_rad == Approx(deg_to_rad(-45.0)).epsilon(1e-12));
}

TEST_CASE("formation steer makes no correction in the dead zone, up to its edge") {
  CHECK(steer_at(Vec2(0, 0), 0.0).heading_correction_rad == 0.0);
  CHECK(steer_at(Vec2(-3, 1.999), 0.0).heading_correction_rad == 0.0);
  CHECK(steer_at(Vec2(-3, 2.0), 0.0).heading_correction_rad == 0.0);
  CHECK(steer_at(Vec2(-3, -2.0), 0.0).heading_correction_rad == 0.0);
  CHECK(steer_at(Vec2(-3, 2.0), 0.0).steer_rad == 0.0);
  CHECK(steer_at(Vec2(-3, 2.001), 0.0).heading_correction_rad == Approx(kPi / 2.0 * 0.001 / 8.0).epsilon(1e-9));
  CHECK(steer_at(Vec2(-3, -2.001), 0.0).heading_correction_rad == Approx(-kPi / 2.0 * 0.001 / 8.0).epsilon(1e-9));
}

TEST_CASE("formation steer heads straight for the axis at and beyond the controlled zone's edge") {
  CHECK(steer_at(Vec2(0, 9.999), 0.0).heading_correction_rad == Approx(kPi / 2.0 * 7.999 / 8.0).epsilon(1e-12));
  CHECK(steer_at(Vec2(0, 10.0), 0.0).heading_correction_rad == kPi / 2.0);
  CHECK(steer_at(Vec2(0, 10.001), 0.0).heading_correction_rad == kPi / 2.0);
  CHECK(steer_at(Vec2(0, -50.0), 0.0).heading_correction_rad == -kPi / 2.0);
  // Heading along Fdir, 50 m right of the axis: desired +90, steer +90 (within the wide limit).
  CHECK(steer_at(Vec2(0, -50.0), 0.0).desired_heading_rad == Approx(kPi / 2.0).epsilon(1e-15));
  CHECK(steer_at(Vec2(0, -50.0), 0.0, 1.5).steer_rad == 1.5);
}

TEST_CASE("formation steer vote is relative to the robot's heading") {
  const FormationSteerResult r = steer_at(Vec2(-5, 6), deg_to_rad(-40.0));
  CHECK(r.desired_heading_rad == Approx(deg_to_rad(-45.0)).epsilon(1e-12));
  CHECK(r.steer_rad == Approx(deg_to_rad(-5.0)).epsilon(1e-12));
}

TEST_CASE("formation steer wraps the difference: desired 170 degrees from -170 is -20, not 340") {
  // Formation heading 170 degrees, robot on the axis (dead zone): desired = Fdir.
  const FormationSteerResult r = steer_at(Vec2(0, 0), deg_to_rad(-170.0), kWideLimit, deg_to_rad(170.0));
  CHECK(r.desired_heading_rad == Approx(deg_to_rad(170.0)).epsilon(1e-12));
  CHECK(r.steer_rad == Approx(deg_to_rad(-20.0)).epsilon(1e-12));
  // And the other way: desired -170 from +170 is +20.
  const FormationSteerResult back = steer_at(Vec2(0, 0), deg_to_rad(170.0), kWideLimit, deg_to_rad(-170.0));
  CHECK(back.steer_rad == Approx(deg_to_rad(20.0)).epsilon(1e-12));
  // Desired 180 from 179: +1 degree, whichever end of the wrap 180 lands on.
  const FormationSteerResult half = steer_at(Vec2(0, 0), deg_to_rad(179.0), kWideLimit, kPi);
  CHECK(half.steer_rad == Approx(deg_to_rad(1.0)).epsilon(1e-9));
}

TEST_CASE("formation steer is clipped to the vehicle's steering limit") {
  const double limit = kHummerMaxSteerRad;
  CHECK(steer_at(Vec2(-5, 6), 0.0, limit).steer_rad == limit * -1.0);
  CHECK(steer_at(Vec2(-5, -6), 0.0, limit).steer_rad == limit);
  // Unclipped just inside the limit: 6 m -> 45 degrees; heading -14 gives -31.
  CHECK(steer_at(Vec2(-5, 6), deg_to_rad(-14.0), limit).steer_rad == Approx(deg_to_rad(-31.0)).epsilon(1e-12));
  // An exact 180-degree difference wraps to -180 and clips right.
  CHECK(steer_at(Vec2(0, 0), 0.0, limit, kPi).steer_rad == -limit);
}

TEST_CASE("formation steer heads straight for Fpos when the formation has stopped") {
  // Fpos 45 degrees away (north-east), robot heading 30: steer +15.
  const FormationSteerResult r = steer_at(Vec2(-10, -10), deg_to_rad(30.0), kWideLimit, 0.0, 0.0);
  CHECK(r.formation_stopped);
  CHECK(r.desired_heading_rad == Approx(deg_to_rad(45.0)).epsilon(1e-12));
  CHECK(r.steer_rad == Approx(deg_to_rad(15.0)).epsilon(1e-12));
  // The threshold: at the stopped speed it counts as stopped, above it as moving.
  CHECK(steer_at(Vec2(-10, -10), 0.0, kWideLimit, 0.0, 0.05).formation_stopped);
  const FormationSteerResult moving = steer_at(Vec2(-10, -10), 0.0, kWideLimit, 0.0, 0.06);
  CHECK_FALSE(moving.formation_stopped);
  CHECK(moving.desired_heading_rad == Approx(kPi / 2.0).epsilon(1e-12));  // 10 m right: ballistic
  // Stopped with Fpos at 170 degrees, heading -170: -20 (wrapped).
  const Vec2 robot = -10.0 * unit_vector(deg_to_rad(170.0));
  const FormationSteerResult wrapped = steer_at(robot, deg_to_rad(-170.0), kWideLimit, 0.0, 0.0);
  CHECK(wrapped.steer_rad == Approx(deg_to_rad(-20.0)).epsilon(1e-9));
}

TEST_CASE("formation steer exactly at a stopped formation's position keeps its heading") {
  const FormationSteerResult r = steer_at(Vec2(0, 0), 1.0, kWideLimit, 0.0, 0.0);
  CHECK(r.formation_stopped);
  CHECK(r.steer_rad == 0.0);
  CHECK(r.desired_heading_rad == Approx(1.0).epsilon(1e-15));
  const FormationSteerResult moving = steer_at(Vec2(0, 0), 1.0, kWideLimit, 0.0, 1.0);
  CHECK(moving.desired_heading_rad == 0.0);
  CHECK(moving.steer_rad == Approx(-1.0).epsilon(1e-15));
}

TEST_CASE("formation steer casts a Gaussian vote of value 1 with its weight and sigma") {
  auto arbiter = TurnArbiter::create({5, 0.4, 0.0, false}, nullptr);
  REQUIRE(arbiter);
  FormationSteerInput in;
  in.robot = Pose2{Vec2(-5, -3.6), 0.0};  // 3.6 m right: (1.6 / 8) * 90 = 18 degrees left
  const FormationSteerResult r = maintain_formation_steer(kSteer, in, *arbiter);
  CHECK(r.steer_rad == Approx(deg_to_rad(18.0)).epsilon(1e-12));
  CHECK(r.vote.centre_rad == r.steer_rad);
  CHECK(r.vote.value == 1.0);
  CHECK(r.vote.weight == 1.5);
  CHECK(r.vote.sigma_rad == 0.08);
  CHECK(arbiter->accepted_votes() == 1);
  // 18 degrees (0.314 rad) lies nearer the 0.4 arc than the 0.2 one.
  for (std::size_t k = 0; k < 5; ++k) {
    const double d = arbiter->arcs().angle_rad(k) - r.steer_rad;
    CHECK(arbiter->totals()[k] == Approx(1.5 * std::exp(-d * d / (2 * 0.08 * 0.08))).epsilon(1e-12));
  }
  CHECK(arbiter->decide().arc_index == 4);
  // The arbiter's own limit clips: 45 degrees becomes 0.4 rad.
  in.robot.position_m = Vec2(-5, -6);
  CHECK(maintain_formation_steer(kSteer, in, *arbiter).steer_rad == 0.4);
}

TEST_CASE("formation steer casts nothing for non-finite input") {
  TurnArbiter arbiter;
  FormationSteerInput in;
  in.formation_position_m = Vec2(kNaN, 0);
  const FormationSteerResult r = maintain_formation_steer(kSteer, in, arbiter);
  CHECK_FALSE(r.input_valid);
  CHECK(r.steer_rad == 0.0);
  CHECK(r.vote.weight == 0.0);
  CHECK(arbiter.accepted_votes() == 0);
  in.formation_position_m = Vec2(0, 0);
  in.robot.heading_rad = kNaN;
  CHECK_FALSE(maintain_formation_steer(kSteer, in, arbiter).input_valid);
  CHECK(formation_heading_correction_rad(kSteer, kNaN) == 0.0);
}
