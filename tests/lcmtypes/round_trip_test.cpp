// Every Cohort LCM type, fully populated, published over memq:// and received
// with every field equal to what was sent.

#include "memq_receiver.hpp"
#include "message_fixtures.hpp"

#include "cohort/lcmtypes/channels.hpp"

#include <catch2/catch.hpp>

namespace cohort::lcmtypes::test {
namespace {

template <typename Message>
void check_round_trip(const std::string& channel) {
  const Message sent = make<Message>();
  const Message received = publish_and_receive(sent, channel);
  check_same(received, sent);
}

TEST_CASE("lcmt_vec2 arrives over memq with both components as sent") {
  check_round_trip<lcmt_vec2>("COHORT/TEST/VEC2");
}

TEST_CASE("lcmt_pose2 arrives over memq with position and heading as sent") {
  check_round_trip<lcmt_pose2>("COHORT/TEST/POSE2");
}

TEST_CASE("lcmt_obstacle arrives over memq with offset and radius as sent") {
  check_round_trip<lcmt_obstacle>("COHORT/TEST/OBSTACLE");
}

TEST_CASE("lcmt_teammate arrives over memq with every field as sent") {
  check_round_trip<lcmt_teammate>("COHORT/TEST/TEAMMATE");
}

TEST_CASE("lcmt_object arrives over memq with kind, colour and geometry as sent") {
  check_round_trip<lcmt_object>("COHORT/TEST/OBJECT");
}

TEST_CASE("lcmt_loop_stats arrives over memq with every counter as sent, 64-bit counts intact") {
  check_round_trip<lcmt_loop_stats>("COHORT/TEST/LOOP_STATS");
}

TEST_CASE("lcmt_robot_birth arrives on the birth channel with every field as sent") {
  check_round_trip<lcmt_robot_birth>(std::string(kBirthChannel));
}

TEST_CASE("lcmt_robot_heartbeat arrives on the robot's heartbeat channel with sequence and loop stats as sent") {
  check_round_trip<lcmt_robot_heartbeat>(robot_channel(11, RobotChannel::heartbeat));
}

TEST_CASE("lcmt_robot_death arrives on the death channel with id, reason and time as sent") {
  check_round_trip<lcmt_robot_death>(std::string(kDeathChannel));
}

TEST_CASE("lcmt_mission_step arrives on the robot's mission channel with members and every clause as sent") {
  check_round_trip<lcmt_mission_step>(robot_channel(4, RobotChannel::mission));
}

TEST_CASE("lcmt_perception arrives on the robot's perception channel with every field and array entry as sent") {
  const lcmt_perception sent = make<lcmt_perception>();
  const lcmt_perception received = publish_and_receive(sent, robot_channel(2, RobotChannel::perception));
  check_same(received, sent);
  // The arrays really travelled: spot values of their last entries.
  REQUIRE(received.obstacles.size() == 3);
  CHECK(received.obstacles[2].radius_m == 0.125);
  REQUIRE(received.teammates.size() == 2);
  CHECK(received.teammates[1].id == 3);
  REQUIRE(received.objects.size() == 2);
  CHECK(received.objects[1].kind == "basket");
  CHECK(received.mission.unit_members == std::vector<std::int32_t>{4, 2, 7, 1});
}

TEST_CASE("lcmt_perception with no obstacles, teammates, objects or members arrives with empty arrays") {
  lcmt_perception sent = make<lcmt_perception>();
  sent.obstacles.clear();
  sent.num_obstacles = 0;
  sent.teammates.clear();
  sent.num_teammates = 0;
  sent.objects.clear();
  sent.num_objects = 0;
  sent.mission.unit_members.clear();
  sent.mission.num_unit_members = 0;
  sent.holding_object_id = -1;
  sent.holding_kind.clear();
  const lcmt_perception received = publish_and_receive(sent, robot_channel(2, RobotChannel::perception));
  check_same(received, sent);
  CHECK(received.obstacles.empty());
  CHECK(received.teammates.empty());
  CHECK(received.objects.empty());
  CHECK(received.mission.unit_members.empty());
  CHECK(received.holding_kind.empty());
}

TEST_CASE("lcmt_command arrives on the robot's command channel with the perception time it answers as sent") {
  check_round_trip<lcmt_command>(robot_channel(2, RobotChannel::command));
}

TEST_CASE("lcmt_robot_status arrives on the robot's status channel with every active behavior as sent") {
  check_round_trip<lcmt_robot_status>(robot_channel(8, RobotChannel::status));
}

TEST_CASE("lcmt_teleautonomy arrives on the unit's teleop channel with direction and magnitude as sent") {
  check_round_trip<lcmt_teleautonomy>(team_channel("Scouts", TeamChannel::teleop));
}

TEST_CASE("lcmt_parameter_change arrives on the params channel with key, value and slider as sent") {
  check_round_trip<lcmt_parameter_change>(std::string(kParamsChannel));
}

TEST_CASE("lcmt_sim_control arrives on the sim control channel with op and value as sent") {
  check_round_trip<lcmt_sim_control>(std::string(kSimControlChannel));
}

TEST_CASE("lcmt_sim_clock arrives on the sim clock channel with time, tick, factor and pause as sent") {
  check_round_trip<lcmt_sim_clock>(std::string(kSimClockChannel));
}

}  // namespace
}  // namespace cohort::lcmtypes::test
