// The BodyServer and the TeamInbox on memq://, with a manual clock: perceptions out
// at the rate with the body's pose and the console's step and joystick, commands
// back to the body, and the safe state when the controller goes quiet or dies.
#include "cohort/body/body_server.hpp"
#include "cohort/body/scripted_body.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/exec/manual_clock.hpp"
#include "cohort/runtime/lcm/convert.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_teleautonomy.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <vector>

using namespace cohort;

namespace {

struct Perceptions {
  std::vector<lcmt_perception> got;
  void on(const ::lcm::ReceiveBuffer* rb, const std::string&) {
    lcmt_perception m;
    if (m.decode(rb->data, 0, rb->data_size) >= 0) got.push_back(m);
  }
};

struct Fixture {
  ::lcm::LCM bus{"memq://"};
  runtime::exec::ManualClock clock{1'000'000'000};
  body::ScriptedBody scripted{{runtime::Pose2{{10, 20}, 0.0}, {}, 2.0}};
  std::unique_ptr<body::BodyServer> server;
  Perceptions perceptions;

  Fixture() {
    body::BodyServerConfig config;
    config.shared_lcm = &bus;
    config.rate_hz = 10.0;
    config.command_timeout_s = 0.5;
    std::string error;
    server = body::BodyServer::create({{3, &scripted}}, config, clock, &error);
    REQUIRE(server);
    bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::perception), &Perceptions::on, &perceptions);
  }
  // Advances the clock by `s` in 10 ms steps, handling messages at each.
  void run_for(double s) {
    for (int i = 0; i < static_cast<int>(s * 100 + 0.5); ++i) {
      clock.advance(10'000'000);
      server->spin_once(0);
      while (bus.handleTimeout(0) > 0) {
      }
    }
  }
  void command(runtime::Vec2 velocity_mps) {
    runtime::Command c;
    c.velocity_mps = velocity_mps;
    lcmt_command m;
    runtime::lcm::to_message(c, 3, 0.0, 0, m);
    bus.publish(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::command), &m);
  }
};

}  // namespace

TEST_CASE("the body server publishes the body's pose at its rate, with the robot's id and body time") {
  Fixture f;
  f.run_for(1.0);
  // The first cycle runs at start, then one every 100 ms.
  REQUIRE(f.perceptions.got.size() >= 10);
  REQUIRE(f.perceptions.got.size() <= 11);
  const auto& last = f.perceptions.got.back();
  CHECK(last.robot_id == 3);
  CHECK(last.pose.position_m.x == 10.0);
  CHECK(last.pose.position_m.y == 20.0);
  CHECK(last.time_s == Approx(1.0).margin(0.1));
  CHECK(f.server->safe(3));  // no command yet
}

TEST_CASE("the console's mission step and its unit's joystick reach the body's perceptions") {
  Fixture f;
  runtime::MissionStep step;
  step.step_index = 2;
  step.command = runtime::MissionCommand::moveto;
  step.has_goal = true;
  step.goal_m = {50, 60};
  lcmt_mission_step m;
  runtime::lcm::to_message(step, m);
  m.unit_name = "scouts";
  f.bus.publish(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::mission), &m);
  f.bus.publish(lcmtypes::robot_channel(4, lcmtypes::RobotChannel::mission), &m);  // not served here
  lcmt_teleautonomy t{};
  t.unit_name = "scouts";
  t.active = true;
  t.direction.x = 0.0;
  t.direction.y = 2.0;  // normalised by the inbox
  t.magnitude = 0.5;
  f.bus.publish(lcmtypes::team_channel("scouts", lcmtypes::TeamChannel::teleop), &t);
  lcmt_teleautonomy other = t;
  other.unit_name = "others";
  other.direction.x = 1.0;
  f.bus.publish(lcmtypes::team_channel("others", lcmtypes::TeamChannel::teleop), &other);
  f.run_for(0.3);
  REQUIRE(!f.perceptions.got.empty());
  const auto& p = f.perceptions.got.back();
  CHECK(p.mission.step_index == 2);
  CHECK(p.mission.goal_m.x == 50.0);
  CHECK(p.teleop_active);
  CHECK(p.teleop_vector.x == 0.0);
  CHECK(p.teleop_vector.y == 0.5);
  CHECK(f.server->inbox().stats().missions == 1);
  CHECK(f.server->inbox().stats().unknown_missions == 1);
  CHECK(f.server->inbox().stats().teleops == 2);
}

TEST_CASE("a joystick out of range is refused and counted, and the perception keeps none") {
  Fixture f;
  lcmt_teleautonomy t{};
  t.unit_name = "scouts";
  t.active = true;
  t.direction.x = 1.0;
  t.magnitude = 1.5;
  f.bus.publish(lcmtypes::team_channel("scouts", lcmtypes::TeamChannel::teleop), &t);
  t.unit_name = "other";  // the channel says scouts
  t.magnitude = 0.5;
  f.bus.publish(lcmtypes::team_channel("scouts", lcmtypes::TeamChannel::teleop), &t);
  f.run_for(0.2);
  CHECK(f.server->inbox().stats().malformed == 2);
  CHECK(f.server->inbox().stats().teleops == 0);
  CHECK_FALSE(f.perceptions.got.back().teleop_active);
}

TEST_CASE("commands move the body, a controller gone quiet leaves it in the safe state") {
  Fixture f;
  f.run_for(0.1);
  f.command({2.0, 0.0});
  f.run_for(0.3);
  CHECK_FALSE(f.server->safe(3));
  CHECK(f.scripted.commands() == 1);
  // 2 m/s east for about 0.3 s.
  CHECK(f.perceptions.got.back().pose.position_m.x == Approx(10.6).margin(0.25));
  CHECK(f.perceptions.got.back().speed_mps == Approx(2.0));
  f.run_for(1.0);  // no command for longer than the 0.5 s timeout
  CHECK(f.server->safe(3));
  CHECK(f.scripted.safe_stops() == 1);
  const double stopped_x = f.perceptions.got.back().pose.position_m.x;
  f.run_for(0.5);
  CHECK(f.perceptions.got.back().pose.position_m.x == stopped_x);
  CHECK(f.perceptions.got.back().speed_mps == 0.0);
  CHECK(f.server->stats().safe_stops == 1);
}

TEST_CASE("a robot that dies leaves its body in the safe state at once") {
  Fixture f;
  f.command({1.0, 0.0});
  f.run_for(0.1);
  REQUIRE_FALSE(f.server->safe(3));
  lcmt_robot_death death{};
  death.robot_id = 3;
  death.reason = "test";
  f.bus.publish(std::string(lcmtypes::kDeathChannel), &death);
  f.run_for(0.05);
  CHECK(f.server->safe(3));
  CHECK(f.scripted.safe_stops() == 1);
}

TEST_CASE("a command on another robot's channel, or naming another id, is not given to the body") {
  Fixture f;
  runtime::Command c;
  lcmt_command m;
  runtime::lcm::to_message(c, 4, 0.0, 0, m);
  f.bus.publish(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::command), &m);  // id 4 on 3's channel
  f.bus.publish(lcmtypes::robot_channel(4, lcmtypes::RobotChannel::command), &m);  // not served: not heard
  f.run_for(0.1);
  CHECK(f.scripted.commands() == 0);
  CHECK(f.server->stats().malformed == 1);
}

TEST_CASE("the body server refuses what cannot be served") {
  ::lcm::LCM bus("memq://");
  runtime::exec::ManualClock clock;
  body::ScriptedBody a{{}};
  body::BodyServerConfig config;
  config.shared_lcm = &bus;
  std::string error;
  CHECK_FALSE(body::BodyServer::create({}, config, clock, &error));
  CHECK(error == "body server: no bodies to serve");
  CHECK_FALSE(body::BodyServer::create({{1, &a}, {1, &a}}, config, clock, &error));
  CHECK(error == "body server: robot 1 has two bodies");
  CHECK_FALSE(body::BodyServer::create({{-1, &a}}, config, clock, &error));
  CHECK(error == "body server: robot id -1: must be >= 0");
  config.rate_hz = 0;
  CHECK_FALSE(body::BodyServer::create({{1, &a}}, config, clock, &error));
  CHECK(error == "body_server.rate_hz = 0.000000: must be > 0");
}

namespace {

void publish_status(::lcm::LCM& bus, std::int32_t id, runtime::Vec2 position_m, std::int64_t cycles = 5) {
  lcmt_robot_status m{};
  m.robot_id = id;
  m.pose.position_m.x = position_m.x();
  m.pose.position_m.y = position_m.y();
  m.pose.heading_rad = 0.5;
  m.speed_mps = 1.5;
  m.loop.cycles = cycles;
  m.num_active_behaviors = 0;
  bus.publish(lcmtypes::robot_channel(id, lcmtypes::RobotChannel::status), &m);
}

}  // namespace

TEST_CASE("the body server gives each perception the other robots where their status reports place them") {
  Fixture f;
  publish_status(f.bus, 7, {13, 24});
  publish_status(f.bus, 3, {99, 99});     // itself: not a teammate
  publish_status(f.bus, 8, {0, 0}, 0);    // no step yet: no pose to go by
  f.run_for(0.3);
  const auto& p = f.perceptions.got.back();
  REQUIRE(p.num_teammates == 1);
  CHECK(p.teammates[0].id == 7);
  CHECK(p.teammates[0].offset_m.x == Approx(3.0));
  CHECK(p.teammates[0].offset_m.y == Approx(4.0));
  CHECK(p.teammates[0].heading_rad == 0.5);
  CHECK(p.teammates[0].speed_mps == 1.5);
  // A report goes stale after teammate_max_age_s (10 s), and a death forgets it at once.
  f.run_for(10.5);
  CHECK(f.perceptions.got.back().num_teammates == 0);
  publish_status(f.bus, 7, {13, 24});
  f.run_for(0.3);
  CHECK(f.perceptions.got.back().num_teammates == 1);
  lcmt_robot_death death{};
  death.robot_id = 7;
  death.reason = "fault";
  f.bus.publish(std::string(lcmtypes::kDeathChannel), &death);
  f.run_for(0.3);
  CHECK(f.perceptions.got.back().num_teammates == 0);
}

TEST_CASE("a body server told not to take teammates from status reports gives only the body's own") {
  ::lcm::LCM bus{"memq://"};
  runtime::exec::ManualClock clock{1'000'000'000};
  body::ScriptedBody scripted{{runtime::Pose2{{10, 20}, 0.0}, {}, 2.0}};
  body::BodyServerConfig config;
  config.shared_lcm = &bus;
  config.teammates_from_status = false;
  std::string error;
  auto server = body::BodyServer::create({{3, &scripted}}, config, clock, &error);
  REQUIRE(server);
  Perceptions perceptions;
  bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::perception), &Perceptions::on, &perceptions);
  publish_status(bus, 7, {13, 24});
  for (int i = 0; i < 30; ++i) {
    clock.advance(10'000'000);
    server->spin_once(0);
    while (bus.handleTimeout(0) > 0) {
    }
  }
  REQUIRE_FALSE(perceptions.got.empty());
  CHECK(perceptions.got.back().num_teammates == 0);
}
