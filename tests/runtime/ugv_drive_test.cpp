// The UGV behaviors together, closing the loop through a kinematic bicycle model
// stepped at a fixed 10 Hz (no clock: each step is one control cycle).
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/avoid_obstacles_steer.hpp"
#include "cohort/runtime/ugv/goal_speed.hpp"
#include "cohort/runtime/ugv/hold_steer.hpp"
#include "cohort/runtime/ugv/maintain_formation_speed.hpp"
#include "cohort/runtime/ugv/maintain_formation_steer.hpp"
#include "cohort/runtime/ugv/obstacle_speed.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/steer_to_goal.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace cohort::runtime;
using namespace cohort::runtime::ugv;

namespace {

constexpr double kDt_s = 0.1;
constexpr double kWheelbase_m = 3.3;  // VehicleGeometry's default

// Rear-axle bicycle model: one step at `speed` with front wheels at `steer`.
void drive(Pose2& pose, double speed_mps, double steer_rad) {
  pose.position_m += speed_mps * kDt_s * unit_vector(pose.heading_rad);
  pose.heading_rad = wrap_angle(pose.heading_rad + speed_mps * kDt_s * std::tan(steer_rad) / kWheelbase_m);
}

struct Obstacle {
  Vec2 centre_m;
  double radius_m;
};

struct CourseRun {
  bool arrived = false;
  int arrival_step = -1;
  double min_body_gap_m = std::numeric_limits<double>::infinity();  // reference point to surface, less half width
  int sign_changes_before_obstacle = 0;
  double final_speed_mps = -1.0;
};

CourseRun run_course(const std::vector<Obstacle>& world, const Vec2& goal, double hold_weight) {
  TurnArbiter turn;
  SpeedArbiter speed;
  const VehicleGeometry vehicle;
  Pose2 pose;
  double steer = 0.0;
  CourseRun run;
  std::vector<ObstacleReading> seen;
  for (int step = 0; step < 600; ++step) {
    seen.clear();
    for (const Obstacle& o : world) {
      ObstacleReading r;
      r.offset_m = o.centre_m - pose.position_m;  // world-aligned, robot-centred
      r.radius_m = o.radius_m;
      seen.push_back(r);
      run.min_body_gap_m = std::min(run.min_body_gap_m, r.offset_m.norm() - o.radius_m - vehicle.half_width_m);
    }
    turn.clear();
    speed.clear();
    steer_to_goal(SteerToGoalConfig{}, pose, goal, turn);
    hold_steer(HoldSteerConfig{hold_weight, 0.1}, steer, turn);
    avoid_obstacles_steer(AvoidObstaclesSteerConfig{}, pose, seen, turn);
    const TurnDecision td = turn.decide();
    goal_speed(GoalSpeedConfig{}, pose.position_m, goal, speed);
    obstacle_speed(ObstacleSpeedConfig{}, pose, td.steer_rad, seen, speed);  // along this cycle's arc
    const SpeedDecision sd = speed.decide();
    if (pose.position_m.x() < world.front().centre_m.x() && steer * td.steer_rad < 0.0)
      ++run.sign_changes_before_obstacle;
    steer = td.steer_rad;
    run.final_speed_mps = sd.speed_mps;
    if (run.arrived) break;  // one more cycle to see the stop vote
    drive(pose, sd.speed_mps, steer);
    if ((goal - pose.position_m).norm() <= GoalSpeedConfig{}.success_radius_m) {
      run.arrived = true;
      run.arrival_step = step;
    }
  }
  return run;
}

}  // namespace

TEST_CASE("a UGV drives around an obstacle on its goal line and stops at the goal") {
  const std::vector<Obstacle> world{{Vec2(20, 0), 1.5}, {Vec2(35, 4), 1.0}, {Vec2(35, -4), 1.0}};
  const CourseRun run = run_course(world, Vec2(60, 0), HoldSteerConfig{}.weight);
  CHECK(run.arrived);
  CHECK(run.arrival_step < 300);  // 58 m at 3 m/s is 194 cycles without detours
  CHECK(run.min_body_gap_m > 0.0);  // the body never touched an obstacle
  CHECK(run.final_speed_mps == 0.0);
  // hold-steer keeps the side it picked (one change of sign: back toward the goal
  // once past)...
  CHECK(run.sign_changes_before_obstacle <= 2);
  // ...where without it the vehicle dithers left and right until late.
  const CourseRun dithering = run_course(world, Vec2(60, 0), 0.0);
  CHECK(dithering.sign_changes_before_obstacle >= 4);
}

TEST_CASE("a UGV passes an obstacle off its goal line on the open side") {
  for (double y : {-1.5, 1.5}) {
    INFO("obstacle at y = " << y);
    const std::vector<Obstacle> world{{Vec2(20, y), 1.5}};
    const CourseRun run = run_course(world, Vec2(60, 0), HoldSteerConfig{}.weight);
    CHECK(run.arrived);
    CHECK(run.min_body_gap_m > 0.0);
  }
}

namespace {

struct FormationRun {
  double max_along_late_m = 0.0;    // largest |fore-aft error| over the last 300 cycles
  double max_lateral_late_m = 0.0;  // largest |lateral error| over the last 300 cycles
  double min_speed_late_mps = std::numeric_limits<double>::infinity();
  double max_speed_late_mps = 0.0;
};

// A leader drives east at 3 m/s, turns 90 degrees left from cycle 400 to 500, then
// drives north; the follower keeps station 10 m behind and 10 m left of it.
FormationRun run_formation(FormationSpeedBase base) {
  TurnArbiter turn;
  SpeedArbiter speed;
  FormationSpeedConfig speed_config;
  speed_config.base = base;
  const FormationSteerConfig steer_config;
  Pose2 leader;
  const double leader_speed_mps = 3.0;
  Pose2 follower{Vec2(-20, 0), 0.0};
  double follower_speed_mps = 3.0, steer = 0.0;
  const Vec2 station_offset_m(-10, 10);  // in the leader's frame
  FormationRun run;
  for (int step = 0; step < 1200; ++step) {
    if (step >= 400 && step < 500) leader.heading_rad += deg_to_rad(90.0) / 100.0;
    leader.position_m += leader_speed_mps * kDt_s * unit_vector(leader.heading_rad);
    const Vec2 station = leader.position_m + rotate(station_offset_m, leader.heading_rad);
    turn.clear();
    speed.clear();
    const FormationSteerResult sr = maintain_formation_steer(
        steer_config, FormationSteerInput{follower, station, leader.heading_rad, leader_speed_mps}, turn);
    hold_steer(HoldSteerConfig{}, steer, turn);
    const FormationSpeedResult pr = maintain_formation_speed(
        speed_config, FormationSpeedInput{follower, follower_speed_mps, station, leader.heading_rad, leader_speed_mps},
        speed);
    steer = turn.decide().steer_rad;
    follower_speed_mps = speed.decide().speed_mps;
    drive(follower, follower_speed_mps, steer);
    if (step >= 900) {
      run.max_along_late_m = std::max(run.max_along_late_m, std::fabs(pr.along_axis_m));
      run.max_lateral_late_m = std::max(run.max_lateral_late_m, std::fabs(sr.lateral_offset_m));
      run.min_speed_late_mps = std::min(run.min_speed_late_mps, follower_speed_mps);
      run.max_speed_late_mps = std::max(run.max_speed_late_mps, follower_speed_mps);
    }
  }
  return run;
}

}  // namespace

TEST_CASE("a UGV follower settles on its station through a turn when corrections add to the formation's speed") {
  const FormationRun run = run_formation(FormationSpeedBase::formation_speed);
  // It settles at the edges of the dead zones (2 m fore-aft, 1 m lateral).
  CHECK(run.max_along_late_m <= FormationSpeedConfig{}.dead_zone_m + 0.25);
  CHECK(run.max_lateral_late_m <= FormationSteerConfig{}.dead_zone_m + 0.05);
  // At the leader's speed.
  CHECK(run.min_speed_late_mps >= 2.95);
  CHECK(run.max_speed_late_mps <= 3.05);
}

TEST_CASE("with the report's SpeedVote = Rmag + correction a follower keeps swinging fore and aft") {
  // Adding the correction to the robot's own speed every cycle integrates the
  // error, undamped: the lateral loop settles, the fore-aft one does not.
  const FormationRun run = run_formation(FormationSpeedBase::robot_speed);
  CHECK(run.max_lateral_late_m <= FormationSteerConfig{}.dead_zone_m + 0.05);
  CHECK(run.max_along_late_m > FormationSpeedConfig{}.dead_zone_m);
  CHECK(run.max_speed_late_mps - run.min_speed_late_mps > 2.0);  // the leader does a steady 3 m/s
}
