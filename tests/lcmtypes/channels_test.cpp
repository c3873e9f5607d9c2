// The channel naming scheme: formatting, its limits, parsing back, and the
// subscription patterns as LCM itself matches them.

#include "cohort/lcmtypes/channels.hpp"

#include "memq_receiver.hpp"
#include "message_fixtures.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <string_view>

namespace cohort::lcmtypes::test {
namespace {

constexpr RobotChannel kAllRobotChannels[] = {RobotChannel::perception, RobotChannel::command,
                                              RobotChannel::status, RobotChannel::heartbeat,
                                              RobotChannel::mission};

// Formatting works at compile time too (it is constexpr and allocation-free).
constexpr std::size_t kCompileTimeLength = [] {
  ChannelBuffer buffer{};
  return format_robot_channel(buffer, 42, RobotChannel::status);
}();
static_assert(kCompileTimeLength == std::string_view("COHORT/ROBOT/42/STATUS").size());
static_assert(parse_robot_channel("COHORT/ROBOT/5/MISSION")->robot_id == 5);

TEST_CASE("robot channels are COHORT/ROBOT/<id>/<KIND> for every kind") {
  CHECK(robot_channel(7, RobotChannel::perception) == "COHORT/ROBOT/7/PERCEPTION");
  CHECK(robot_channel(7, RobotChannel::command) == "COHORT/ROBOT/7/COMMAND");
  CHECK(robot_channel(7, RobotChannel::status) == "COHORT/ROBOT/7/STATUS");
  CHECK(robot_channel(7, RobotChannel::heartbeat) == "COHORT/ROBOT/7/HEARTBEAT");
  CHECK(robot_channel(7, RobotChannel::mission) == "COHORT/ROBOT/7/MISSION");
}

TEST_CASE("robot ids are written in decimal without padding, from 0 to the int32 maximum") {
  CHECK(robot_channel(0, RobotChannel::status) == "COHORT/ROBOT/0/STATUS");
  CHECK(robot_channel(9, RobotChannel::status) == "COHORT/ROBOT/9/STATUS");
  CHECK(robot_channel(10, RobotChannel::status) == "COHORT/ROBOT/10/STATUS");
  CHECK(robot_channel(1000, RobotChannel::status) == "COHORT/ROBOT/1000/STATUS");
  CHECK(robot_channel(std::numeric_limits<std::int32_t>::max(), RobotChannel::perception) ==
        "COHORT/ROBOT/2147483647/PERCEPTION");
}

TEST_CASE("a negative robot id makes no channel") {
  CHECK(robot_channel(-1, RobotChannel::command).empty());
  CHECK(robot_channel(std::numeric_limits<std::int32_t>::min(), RobotChannel::command).empty());
  ChannelBuffer buffer{};
  buffer.fill('x');
  CHECK(format_robot_channel(buffer, -1, RobotChannel::command) == 0);
  CHECK(buffer[0] == '\0');
}

TEST_CASE("formatting into a caller's buffer writes the name and a NUL when it fits, nothing when it does not") {
  const std::string_view expected = "COHORT/ROBOT/12/HEARTBEAT";  // 25 characters
  char exact[26];
  CHECK(format_robot_channel(exact, 12, RobotChannel::heartbeat) == expected.size());
  CHECK(std::string_view(exact) == expected);

  char one_short[25];
  one_short[0] = 'x';
  CHECK(format_robot_channel(one_short, 12, RobotChannel::heartbeat) == 0);
  CHECK(one_short[0] == '\0');

  CHECK(format_robot_channel(std::span<char>(), 12, RobotChannel::heartbeat) == 0);
}

TEST_CASE("the longest names fit a ChannelBuffer") {
  ChannelBuffer buffer{};
  const std::int32_t max_id = std::numeric_limits<std::int32_t>::max();
  for (const RobotChannel kind : kAllRobotChannels) {
    const std::size_t length = format_robot_channel(buffer, max_id, kind);
    CHECK(length > 0);
    CHECK(length < kChannelBufferSize);
  }
  const std::string longest_unit(kMaxUnitNameLength, 'U');
  CHECK(format_team_channel(buffer, longest_unit, TeamChannel::teleop) == 12 + 31 + 7);
}

TEST_CASE("team channels are COHORT/TEAM/<unit>/<KIND> with the unit as spelled") {
  CHECK(team_channel("Scouts", TeamChannel::teleop) == "COHORT/TEAM/Scouts/TELEOP");
  CHECK(team_channel("scouts", TeamChannel::teleop) == "COHORT/TEAM/scouts/TELEOP");
  CHECK(team_channel("Alpha_2-b", TeamChannel::teleop) == "COHORT/TEAM/Alpha_2-b/TELEOP");
  CHECK(team_channel("A", TeamChannel::teleop) == "COHORT/TEAM/A/TELEOP");
}

TEST_CASE("unit names of 1 to 31 letters, digits, '_' or '-' are valid and nothing else is") {
  CHECK(is_valid_unit_name("A"));
  CHECK(is_valid_unit_name(std::string(31, 'a')));
  CHECK_FALSE(is_valid_unit_name(std::string(32, 'a')));
  CHECK_FALSE(is_valid_unit_name(""));
  CHECK_FALSE(is_valid_unit_name("Red/Blue"));
  CHECK_FALSE(is_valid_unit_name("Red.Team"));
  CHECK_FALSE(is_valid_unit_name("Red Team"));
  CHECK_FALSE(is_valid_unit_name("Team*"));
  CHECK(team_channel(std::string(32, 'a'), TeamChannel::teleop).empty());
  CHECK(team_channel("Red/Blue", TeamChannel::teleop).empty());
  CHECK(team_channel("", TeamChannel::teleop).empty());
}

TEST_CASE("every channel of the scheme is distinct") {
  std::set<std::string> names = {std::string(kBirthChannel), std::string(kDeathChannel),
                                 std::string(kParamsChannel), std::string(kSimControlChannel),
                                 std::string(kSimClockChannel), team_channel("Scouts", TeamChannel::teleop)};
  for (const RobotChannel kind : kAllRobotChannels) {
    names.insert(robot_channel(1, kind));
    names.insert(robot_channel(2, kind));
  }
  CHECK(names.size() == 6 + 2 * 5);
}

TEST_CASE("a formatted robot channel parses back to its id and kind") {
  for (const RobotChannel kind : kAllRobotChannels) {
    for (const std::int32_t id : {0, 1, 9, 10, 255, std::numeric_limits<std::int32_t>::max()}) {
      INFO("id " << id << " kind " << suffix(kind));
      const auto parsed = parse_robot_channel(robot_channel(id, kind));
      REQUIRE(parsed.has_value());
      CHECK(parsed->robot_id == id);
      CHECK(parsed->kind == kind);
    }
  }
}

TEST_CASE("names that format_robot_channel cannot make do not parse as robot channels") {
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/007/STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/-1/STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/+1/STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/2147483648/STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/99999999999999999999/STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT//STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/7"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/7/"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/7/status"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/7/STATUS/X"));
  CHECK_FALSE(parse_robot_channel("COHORT/ROBOT/7x/STATUS"));
  CHECK_FALSE(parse_robot_channel("COHORT/TEAM/Scouts/TELEOP"));
  CHECK_FALSE(parse_robot_channel(kBirthChannel));
  CHECK(parse_robot_channel("COHORT/ROBOT/0/STATUS").has_value());
}

TEST_CASE("a formatted team channel parses back to its unit and kind and other names do not parse") {
  const std::string channel = team_channel("Scouts", TeamChannel::teleop);
  const auto parsed = parse_team_channel(channel);
  REQUIRE(parsed.has_value());
  CHECK(parsed->unit_name == "Scouts");
  CHECK(parsed->kind == TeamChannel::teleop);
  CHECK_FALSE(parse_team_channel("COHORT/TEAM//TELEOP"));
  CHECK_FALSE(parse_team_channel("COHORT/TEAM/Scouts/teleop"));
  CHECK_FALSE(parse_team_channel("COHORT/TEAM/Scouts"));
  CHECK_FALSE(parse_team_channel("COHORT/TEAM/Red.Team/TELEOP"));
  CHECK_FALSE(parse_team_channel("COHORT/TEAM/" + std::string(32, 'a') + "/TELEOP"));
  CHECK_FALSE(parse_team_channel("COHORT/ROBOT/1/STATUS"));
}

TEST_CASE("an LCM subscription to a robot pattern receives that kind from every robot and nothing else") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  Collector<lcmt_robot_status> statuses;
  REQUIRE(lcm.subscribe(std::string(robot_channel_pattern(RobotChannel::status)),
                        &Collector<lcmt_robot_status>::on_message, &statuses) != nullptr);

  lcmt_robot_status status = make<lcmt_robot_status>();
  for (const std::int32_t id : {3, 12, 0}) {
    status.robot_id = id;
    REQUIRE(lcm.publish(robot_channel(id, RobotChannel::status), &status) == 0);
  }
  // Same type, other channels: another kind, the team family, a look-alike.
  REQUIRE(lcm.publish(robot_channel(3, RobotChannel::heartbeat), &status) == 0);
  REQUIRE(lcm.publish("COHORT/ROBOT/3/STATUS/OLD", &status) == 0);
  REQUIRE(lcm.publish("COHORT/ROBOT/x/STATUS", &status) == 0);
  REQUIRE(lcm.publish(team_channel("Scouts", TeamChannel::teleop), &status) == 0);

  drain(lcm);
  REQUIRE(statuses.messages.size() == 3);
  CHECK(statuses.channels == std::vector<std::string>{"COHORT/ROBOT/3/STATUS", "COHORT/ROBOT/12/STATUS",
                                                      "COHORT/ROBOT/0/STATUS"});
  for (std::size_t i = 0; i < 3; ++i) {
    const auto parsed = parse_robot_channel(statuses.channels[i]);
    REQUIRE(parsed.has_value());
    CHECK(parsed->robot_id == statuses.messages[i].robot_id);
    CHECK(parsed->kind == RobotChannel::status);
  }
}

TEST_CASE("an LCM subscription to the team teleop pattern receives every unit's teleop") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  Collector<lcmt_teleautonomy> teleops;
  REQUIRE(lcm.subscribe(std::string(team_channel_pattern(TeamChannel::teleop)),
                        &Collector<lcmt_teleautonomy>::on_message, &teleops) != nullptr);
  lcmt_teleautonomy teleop = make<lcmt_teleautonomy>();
  for (const char* unit : {"Scouts", "Alpha_2-b"}) {
    teleop.unit_name = unit;
    REQUIRE(lcm.publish(team_channel(unit, TeamChannel::teleop), &teleop) == 0);
  }
  REQUIRE(lcm.publish("COHORT/TEAM/Scouts/TELEOP/X", &teleop) == 0);
  drain(lcm);
  REQUIRE(teleops.messages.size() == 2);
  CHECK(teleops.channels == std::vector<std::string>{"COHORT/TEAM/Scouts/TELEOP", "COHORT/TEAM/Alpha_2-b/TELEOP"});
  CHECK(parse_team_channel(teleops.channels[1])->unit_name == teleops.messages[1].unit_name);
}

}  // namespace
}  // namespace cohort::lcmtypes::test
