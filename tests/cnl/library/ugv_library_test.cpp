// ugv.cnl compiled (ugv_network.cnl) against the runtime's UGV behaviors and arbiters
// called directly in the same order: the same votes, the same decisions, the same
// steer_speed command, bit for bit.

#include "cnl_lib_ugv_network.hpp"
#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/avoid_obstacles_steer.hpp"
#include "cohort/runtime/ugv/goal_speed.hpp"
#include "cohort/runtime/ugv/hold_steer.hpp"
#include "cohort/runtime/ugv/maintain_formation_speed.hpp"
#include "cohort/runtime/ugv/maintain_formation_steer.hpp"
#include "cohort/runtime/ugv/obstacle_speed.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/steer_to_goal.hpp"
#include "cohort/runtime/ugv/swept_path.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <variant>

namespace {

using namespace cohort::runtime;
using namespace cohort::runtime::ugv;
using Network = cohort::generated::ugv_network::UgvNetwork;

// The network's parameters and constants.
constexpr double kMaxSpeed = 5.0, kMaxSteer = 0.5585, kWheelbase = 3.3, kHalfWidth = 1.1;

std::unique_ptr<Network> make_network() {
  std::string error;
  auto network = Network::create(7, &error);
  INFO(error);
  REQUIRE(network);
  return network;
}

// Robot 1 at `position` heading `heading`, teammate 2 at (20, 30) world, a line
// formation moving toward (60, 10), two obstacles ahead.
Perception scene(const Vec2& position, double heading_rad, double steer_rad) {
  Perception p;
  p.time_s = 1.0;
  p.robot_id = 1;
  p.pose = Pose2{position, heading_rad};
  p.speed_mps = 2.0;
  p.steer_rad = steer_rad;
  p.obstacles.push_back(ObstacleReading{Vec2(8, 1) - position, 1.5});
  p.obstacles.push_back(ObstacleReading{Vec2(12, -4) - position, 2.0});
  TeammateReading mate;
  mate.id = 2;
  mate.offset_m = Vec2(20, 30) - position;
  p.teammates.push_back(mate);
  p.mission.step_index = 0;
  p.mission.command = MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(60, 10);
  p.mission.formation = FormationShape::line;
  p.mission.speed_mps = 1.5;
  return p;
}

// The network's wiring, by hand: station from the formation, then the votes in the
// network's order.
struct Direct {
  TurnDecision turn;
  SpeedDecision speed;
  double curvature = 0.0;
  double clearance_m = 0.0;
  bool station = false;
  bool in_place = false;
};

Direct direct(const Perception& p, FormationHeading& heading, bool& heading_known) {
  BoundedList<std::int32_t, kMaxUnitMembers> members;
  collect_unit_members(p, members);
  const std::span<const std::int32_t> unit{members.begin(), members.size()};
  const Vec2 centre = unit_mean_position(unit, p);
  if (!heading_known) heading.reset(direction_of(p.mission.goal_m - centre));
  heading_known = true;
  heading.update(centre, p.mission.goal_m);
  FormationConfig fc;
  fc.shape = p.mission.formation;
  fc.reference = p.mission.reference;
  fc.spacing_m = 20;
  fc.slop_m = 4;
  const FormationPosition station = detect_formation_position(fc, unit, p, heading.heading_rad());
  const double formation_speed = std::min(p.mission.speed_mps, kMaxSpeed);
  const std::span<const ObstacleReading> obstacles{p.obstacles.begin(), p.obstacles.size()};

  std::string error;
  TurnArbiterConfig tc;
  tc.max_steer_rad = kMaxSteer;
  auto turn = TurnArbiter::create(tc, &error);
  REQUIRE(turn);
  steer_to_goal(SteerToGoalConfig{1.0, 0.25}, p.pose, p.mission.goal_m, *turn);
  hold_steer(HoldSteerConfig{}, p.steer_rad, *turn);
  avoid_obstacles_steer(AvoidObstaclesSteerConfig{{kWheelbase, kHalfWidth}, 0.5, 15.0, 2.0}, p.pose, obstacles, *turn);
  FormationSteerConfig steer_config;
  steer_config.dead_zone_m = 1;
  steer_config.controlled_zone_m = 8;
  if (station.has_station)
    maintain_formation_steer(steer_config, FormationSteerInput{p.pose, station.station_m, station.heading_rad, formation_speed},
                             *turn);
  Direct out;
  out.station = station.has_station;
  out.in_place = in_formation(fc, station, p.pose.position_m);
  out.turn = turn->decide();

  auto speed = SpeedArbiter::create(SpeedArbiterConfig{kMaxSpeed}, &error);
  REQUIRE(speed);
  goal_speed(GoalSpeedConfig{3, 10, 2}, p.pose.position_m, p.mission.goal_m, *speed);
  obstacle_speed(ObstacleSpeedConfig{{kWheelbase, kHalfWidth}, 0.5, 10, 3}, p.pose, out.turn.steer_rad, obstacles, *speed);
  if (station.has_station)
    maintain_formation_speed(FormationSpeedConfig{2, 10, 1, FormationSpeedBase::formation_speed},
                             FormationSpeedInput{p.pose, p.speed_mps, station.station_m, station.heading_rad, formation_speed},
                             *speed);
  out.speed = speed->decide();

  out.curvature = path_curvature_per_m(out.turn.steer_rad, kWheelbase);
  const EgocentricFrame frame(p.pose.heading_rad);
  out.clearance_m = 20.0;
  for (const auto& o : obstacles) {
    const auto s = first_contact_m(out.curvature, frame(o.offset_m), o.radius_m + kHalfWidth + 0.5, 20.0);
    if (s) out.clearance_m = std::min(out.clearance_m, *s);
  }
  return out;
}

}  // namespace

TEST_CASE("ugv.cnl steers and sets the speed as the runtime's behaviors and arbiters do") {
  auto network = make_network();
  FormationHeading heading;
  bool heading_known = false;
  // A few poses along the way, each one cycle; the wheels keep the last decision.
  const Vec2 positions[] = {{0, 0}, {1.5, 0.4}, {3.2, 0.2}, {4.0, -1.0}, {40, 12}, {58.5, 10.2}};
  const double headings[] = {0.2, 0.1, -0.3, 0.4, 0.0, 0.05};
  double steer = 0.05;
  int with_station = 0, blocked = 0;
  for (std::size_t i = 0; i < std::size(positions); ++i) {
    const Perception p = scene(positions[i], headings[i], steer);
    Command command;
    network->step(p, command);
    const Direct want = direct(p, heading, heading_known);
    INFO("cycle " << i);
    CHECK(network->turn().steer_rad == want.turn.steer_rad);
    CHECK(network->turn().arc_index == want.turn.arc_index);
    CHECK(network->turn().vote == want.turn.vote);
    CHECK(network->turn().raw_vote == want.turn.raw_vote);
    CHECK(network->steer() == want.turn.steer_rad);
    CHECK(network->speed().speed_mps == want.speed.speed_mps);
    CHECK(network->speed().winner_index == want.speed.winner_index);
    CHECK(network->speed().winner.view() == want.speed.winner.view());
    CHECK(network->chosen_speed() == want.speed.speed_mps);
    CHECK(network->curvature() == want.curvature);
    CHECK(network->clearance() == want.clearance_m);
    CHECK(std::holds_alternative<GaussianVote>(network->keep_axis()) == want.station);
    CHECK(network->formation_vote().has_value() == want.station);
    CHECK(network->in_place() == want.in_place);
    CHECK(command.mode == CommandMode::steer_speed);
    CHECK(command.steer_rad == want.turn.steer_rad);
    CHECK(command.speed_mps == want.speed.speed_mps);
    if (want.station) ++with_station;
    if (std::get<ArcVotes>(network->avoid()).values[network->arcs().straight_index()] < 0) ++blocked;
    steer = command.steer_rad;
  }
  CHECK(with_station > 0);  // the formation behaviors took part
  CHECK(blocked > 0);       // and the obstacles were in the way
}

TEST_CASE("ugv.cnl's votes are the runtime behaviors' own") {
  auto network = make_network();
  const Perception p = scene({1, 0}, 0.3, -0.1);
  Command command;
  network->step(p, command);
  const SteeringArcs arcs(SteeringArcsConfig{30, kMaxSteer});
  REQUIRE(network->arcs().count() == 30);
  for (std::size_t k = 0; k < arcs.count(); ++k) CHECK(network->arcs().angle_rad(k) == arcs.angle_rad(k));

  const auto goal = steer_to_goal(SteerToGoalConfig{1.0, 0.25}, p.pose, p.mission.goal_m, kMaxSteer);
  const auto& goal_vote = std::get<GaussianVote>(network->to_goal());
  CHECK(goal_vote.centre_rad == goal.vote.centre_rad);
  CHECK(goal_vote.weight == goal.vote.weight);
  CHECK(goal_vote.sigma_rad == goal.vote.sigma_rad);

  const auto hold = hold_steer(HoldSteerConfig{}, -0.1, kMaxSteer);
  CHECK(std::get<GaussianVote>(network->hold()).centre_rad == hold.vote.centre_rad);

  const auto avoid = avoid_obstacles_steer(AvoidObstaclesSteerConfig{{kWheelbase, kHalfWidth}, 0.5, 15.0, 2.0}, p.pose,
                                           {p.obstacles.begin(), p.obstacles.size()}, arcs);
  const auto& votes = std::get<ArcVotes>(network->avoid());
  REQUIRE(votes.count == avoid.votes.count);
  for (std::size_t k = 0; k < votes.count; ++k) CHECK(votes.values[k] == avoid.votes.values[k]);
  CHECK(votes.weight == 2.0);

  const auto speed = goal_speed(GoalSpeedConfig{3, 10, 2}, p.pose.position_m, p.mission.goal_m, kMaxSpeed);
  REQUIRE(network->goal_vote());
  CHECK(network->goal_vote()->first.view() == "goal_speed");
  CHECK(network->goal_vote()->second == speed.speed_vote_mps);
  const auto slow = obstacle_speed(ObstacleSpeedConfig{{kWheelbase, kHalfWidth}, 0.5, 10, 3}, p.pose, network->steer(),
                                   {p.obstacles.begin(), p.obstacles.size()}, kMaxSpeed);
  REQUIRE(network->obstacle_vote());
  CHECK(network->obstacle_vote()->first.view() == "obstacle_speed");
  CHECK(network->obstacle_vote()->second == slow.speed_vote_mps);
  REQUIRE(network->formation_vote());
  CHECK(network->formation_vote()->first.view() == "maintain_formation_speed");
}

TEST_CASE("ugv.cnl votes nothing and stands still without a goal") {
  auto network = make_network();
  Perception p = scene({0, 0}, 0.0, 0.0);
  p.mission.has_goal = false;
  p.mission.formation = FormationShape::none;
  Command command;
  network->step(p, command);
  CHECK(std::holds_alternative<std::monostate>(network->to_goal()));
  CHECK(std::holds_alternative<std::monostate>(network->keep_axis()));
  CHECK_FALSE(network->goal_vote().has_value());
  CHECK_FALSE(network->formation_vote().has_value());
  CHECK(command.mode == CommandMode::steer_speed);
  CHECK(command.steer_rad == 0.0);
  CHECK(command.speed_mps == 0.0);
}

TEST_CASE("ugv.cnl's checks refuse a bad arc count and follow a changed parameter") {
  auto network = make_network();
  std::string error;
  CHECK_FALSE(network->parameters().set("arc_count", 30.5, &error));
  CHECK(error.find("steering_arcs.arc_count") != std::string::npos);
  REQUIRE(network->parameters().set("arc_count", 11, &error));
  Command command;
  network->step(scene({0, 0}, 0.2, 0.0), command);
  CHECK(network->arcs().count() == 11);
  CHECK(network->turn().arc_index < 11);
  CHECK(std::get<ArcVotes>(network->avoid()).count == 11);
}
