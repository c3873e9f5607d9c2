// runtime::lcm::refusal: a message that decoded is still refused when a value in it is
// out of range, and the reason names the field.
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"

#include <catch2/catch.hpp>

#include <limits>

namespace rl = cohort::runtime::lcm;
using cohort::runtime::Vec2;
using cohort::lcmt_command;
using cohort::lcmt_perception;
using cohort::lcmt_robot_status;
using cohort::lcmt_sim_state;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

cohort::runtime::Perception a_perception() {
  cohort::runtime::Perception p;
  p.time_s = 2.5;
  p.robot_id = 3;
  p.pose.position_m = Vec2(10, 20);
  p.obstacles.push_back({Vec2(12, 3), 2.0});
  cohort::runtime::TeammateReading mate;
  mate.id = 4;
  mate.offset_m = Vec2(-20, 5);
  p.teammates.push_back(mate);
  p.mission.command = cohort::runtime::MissionCommand::moveto;
  p.mission.goal_m = Vec2(300, 40);
  p.mission.unit_members.push_back(3);
  return p;
}

lcmt_perception a_perception_message() {
  lcmt_perception m;
  rl::to_message(a_perception(), m);
  return m;
}

}  // namespace

TEST_CASE("a perception, a command and a status in range are taken") {
  CHECK(rl::refusal(a_perception_message()) == "");
  lcmt_command c;
  rl::to_message(cohort::runtime::Command{}, 3, 2.5, 25, c);
  CHECK(rl::refusal(c) == "");
  lcmt_robot_status s{};
  s.robot_id = 3;
  CHECK(rl::refusal(s) == "");
  lcmt_sim_state state{};
  state.num_robots = 1;
  state.robots.resize(1);
  CHECK(rl::refusal(state) == "");
}

TEST_CASE("a perception is refused for the first value out of range, named by its field") {
  auto m = a_perception_message();
  m.pose.position_m.x = kNaN;
  CHECK(rl::refusal(m) == "pose.position_m.x is nan: not a finite number");
  m = a_perception_message();
  m.time_s = -1.0;
  CHECK(rl::refusal(m) == "time_s is -1: negative");
  m = a_perception_message();
  m.obstacles[0].radius_m = -2.0;
  CHECK(rl::refusal(m) == "obstacles[0].radius_m is -2: negative");
  m = a_perception_message();
  m.teammates[0].offset_m.y = kInf;
  CHECK(rl::refusal(m) == "teammates[0].offset_m.y is inf: not a finite number");
  m = a_perception_message();
  m.mission.command = 42;
  CHECK(rl::refusal(m) == "mission.command is 42: not in 0..8");
  m = a_perception_message();
  m.mission.unit_members[0] = -5;
  CHECK(rl::refusal(m) == "mission.unit_members[0] is -5: not in 0..1048575");
  m = a_perception_message();
  m.robot_id = -1;
  CHECK(rl::refusal(m) == "robot_id is -1: not in 0..1048575");
  m = a_perception_message();
  m.tick = -3;
  CHECK(rl::refusal(m) == "tick is -3: negative");
}

TEST_CASE("a command with an unknown mode or action, or a speed that is not a number, is refused") {
  lcmt_command c;
  rl::to_message(cohort::runtime::Command{}, 3, 2.5, 25, c);
  c.mode = 7;
  CHECK(rl::refusal(c) == "mode is 7: not in 0..1");
  rl::to_message(cohort::runtime::Command{}, 3, 2.5, 25, c);
  c.action = -1;
  CHECK(rl::refusal(c) == "action is -1: not in 0..2");
  rl::to_message(cohort::runtime::Command{}, 3, 2.5, 25, c);
  c.speed_mps = kNaN;
  CHECK(rl::refusal(c) == "speed_mps is nan: not a finite number");
  rl::to_message(cohort::runtime::Command{}, 3, 2.5, 25, c);
  c.perception_tick = -1;
  CHECK(rl::refusal(c) == "perception_tick is -1: negative");
}

TEST_CASE("a status or a simulator state with a robot id out of range or a pose that is not a number is refused") {
  lcmt_robot_status s{};
  s.robot_id = 1 << 24;
  CHECK(rl::refusal(s) == "robot_id is 16777216: not in 0..1048575");
  s.robot_id = 2;
  s.pose.heading_rad = kNaN;
  CHECK(rl::refusal(s) == "pose.heading_rad is nan: not a finite number");
  lcmt_sim_state state{};
  state.num_robots = 2;
  state.robots.resize(2);
  state.robots[1].pose.position_m.y = kInf;
  CHECK(rl::refusal(state) == "robots[1].pose.position_m.y is inf: not a finite number");
}

TEST_CASE("a simulator state with an object whose place is not a number or whose radius is negative is refused") {
  lcmt_sim_state state{};
  state.num_objects = 2;
  state.objects.resize(2);
  CHECK(rl::refusal(state) == "");
  state.objects[1].position_m.x = kNaN;
  CHECK(rl::refusal(state) == "objects[1].position_m.x is nan: not a finite number");
  state.objects[1].position_m.x = 3.0;
  state.objects[0].radius_m = -0.5;
  CHECK(rl::refusal(state) == "objects[0].radius_m is -0.5: negative");
}
