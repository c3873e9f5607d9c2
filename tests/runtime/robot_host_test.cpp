#include "cohort/lcmtypes/channels.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"
#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/runtime/exec/manual_clock.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/runtime/lcm/robot_host.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_parameter_refusal.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_sim_control.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <unistd.h>
#include <vector>

using namespace cohort;
using namespace cohort::runtime;
namespace rl = cohort::runtime::lcm;

namespace {

struct Peer {
  std::vector<lcmt_command> commands;
  std::vector<lcmt_robot_birth> births;
  std::vector<lcmt_robot_death> deaths;
  std::vector<lcmt_robot_status> statuses;
  std::vector<lcmt_parameter_refusal> refusals;
  void on_refusal(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_parameter_refusal* m) {
    refusals.push_back(*m);
  }
  void on_command(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_command* m) { commands.push_back(*m); }
  void on_birth(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_birth* m) { births.push_back(*m); }
  void on_death(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_death* m) { deaths.push_back(*m); }
  void on_status(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_status* m) { statuses.push_back(*m); }
};

Perception perception_at(double t) {
  Perception p;
  p.time_s = t;
  p.robot_id = 3;
  p.pose.position_m = Vec2(10, 20);
  p.obstacles.push_back({Vec2(12, 3), 2.0});
  TeammateReading mate;
  mate.id = 4;
  mate.offset_m = Vec2(-20, 5);
  p.teammates.push_back(mate);
  p.mission.step_index = 1;
  p.mission.command = MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(300, 40);
  p.mission.formation = FormationShape::wedge;
  p.mission.unit_members.push_back(3);
  p.mission.unit_members.push_back(4);
  return p;
}

struct Fixture {
  ::lcm::LCM bus{"memq://"};
  Peer peer;
  std::unique_ptr<FormationRobot> robot;
  std::unique_ptr<FormationRobot> twin;  // stepped directly, for comparison
  std::unique_ptr<rl::RobotHost> host;
  // `status_period_s` 0: the tests ask for each status (no timing in tests).
  explicit Fixture(double status_period_s = 0.0) {
    std::string error;
    FormationRobotConfig config;
    config.noise.seed = 77;
    robot = FormationRobot::create(config, &error);
    twin = FormationRobot::create(config, &error);
    rl::RobotHostConfig host_config;
    host_config.id = 3;
    host_config.shared_lcm = &bus;
    host_config.status_period_s = status_period_s;
    host = rl::RobotHost::create(*robot, host_config, &error);
    REQUIRE(host);
    bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::command), &Peer::on_command, &peer);
    bus.subscribe(std::string(lcmtypes::kBirthChannel), &Peer::on_birth, &peer);
    bus.subscribe(std::string(lcmtypes::kDeathChannel), &Peer::on_death, &peer);
    bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::status), &Peer::on_status, &peer);
  }
  void deliver() {
    while (bus.handleTimeout(0) > 0) {
    }
  }
  // As the server sends it: tick round(10 t) at 10 Hz, unless told.
  void send(const Perception& p) { send(p, std::llround(p.time_s * 10.0)); }
  void send(const Perception& p, std::int64_t tick) {
    lcmt_perception m;
    rl::to_message(p, m);
    m.tick = tick;
    bus.publish(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::perception), &m);
  }
};

}  // namespace

TEST_CASE("robot host answers each perception with the command the controller computes") {
  Fixture f;
  for (int tick = 0; tick < 5; ++tick) {
    const Perception p = perception_at(0.1 * tick);
    f.send(p);
    f.host->spin_once(0);
    while (f.bus.handleTimeout(0) > 0) {
    }
    Command direct;
    f.twin->step(p, direct);
    REQUIRE(f.peer.commands.size() == static_cast<std::size_t>(tick + 1));
    const auto& c = f.peer.commands.back();
    CHECK(c.robot_id == 3);
    CHECK(c.perception_time_s == p.time_s);  // exact echo, for lockstep
    CHECK(c.perception_tick == tick);
    CHECK(c.velocity_mps.x == direct.velocity_mps.x());  // bit for bit
    CHECK(c.velocity_mps.y == direct.velocity_mps.y());
  }
  CHECK(f.host->stats().perceptions == 5);
  CHECK(f.host->stats().commands == 5);
}

TEST_CASE("robot host answers a perception sent again with the same command, stepping once") {
  Fixture f;
  auto exchange = [&](const Perception& p) {
    f.send(p);
    f.host->spin_once(0);
    f.deliver();
  };
  Command direct;
  for (int tick = 0; tick < 3; ++tick) {
    const Perception p = perception_at(0.1 * tick);
    exchange(p);
    exchange(p);  // the server sent it again: its answer was slow or lost
    f.twin->step(p, direct);  // the twin steps once per tick
    REQUIRE(f.peer.commands.size() == static_cast<std::size_t>(2 * (tick + 1)));
    const auto& first = f.peer.commands[f.peer.commands.size() - 2];
    const auto& again = f.peer.commands.back();
    CHECK(again.perception_time_s == p.time_s);
    CHECK(again.perception_tick == first.perception_tick);
    CHECK(first.perception_tick == tick);
    CHECK(again.velocity_mps.x == first.velocity_mps.x);
    CHECK(again.velocity_mps.y == first.velocity_mps.y);
    CHECK(first.velocity_mps.x == direct.velocity_mps.x());  // stepped once: still the twin's, bit for bit
    CHECK(first.velocity_mps.y == direct.velocity_mps.y());
  }
  CHECK(f.host->stats().commands == 3);
  CHECK(f.host->stats().repeated_commands == 3);

  // After a reset the clock starts again: a perception at the time last stepped is a
  // new tick and is stepped.
  lcmt_sim_control reset{};
  reset.op = lcmt_sim_control::OP_RESET;
  f.bus.publish(std::string(lcmtypes::kSimControlChannel), &reset);
  f.host->spin_once(0);
  exchange(perception_at(0.2));
  CHECK(f.host->stats().commands == 4);
  CHECK(f.host->stats().repeated_commands == 3);
}

TEST_CASE("robot host tells a perception sent again from a new one by its tick, not its time") {
  Fixture f;
  auto exchange = [&](const Perception& p, std::int64_t tick) {
    f.send(p, tick);
    f.host->spin_once(0);
    f.deliver();
  };
  Command direct;
  const Perception p = perception_at(0.0);
  exchange(p, 0);
  f.twin->step(p, direct);
  exchange(p, 1);  // a new tick at the same time: stepped
  f.twin->step(p, direct);
  exchange(p, 1);  // tick 1 again: answered, not stepped
  CHECK(f.host->stats().commands == 2);
  CHECK(f.host->stats().repeated_commands == 1);
  REQUIRE(f.peer.commands.size() == 3);
  CHECK(f.peer.commands[1].perception_tick == 1);
  CHECK(f.peer.commands[2].perception_tick == 1);
  CHECK(f.peer.commands[2].velocity_mps.x == direct.velocity_mps.x());  // the twin's second step, bit for bit
  CHECK(f.peer.commands[2].velocity_mps.y == direct.velocity_mps.y());
}

namespace {

// Robot `id`'s perceptions and commands, on a udpm URL of the test's own.
struct LinkPeer {
  std::vector<std::int32_t> heard;  // the robot ids of the commands heard
  void on_command(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_command* m) { heard.push_back(m->robot_id); }
};

}  // namespace

TEST_CASE("on udpm each robot host hears only its own link port: the run's port + 1 + its id") {
  // A port of this process's own (several builds' tests may run at once).
  const int port = 30000 + static_cast<int>(getpid() % 5000) * 2;
  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
  std::string link0, link1;
  REQUIRE(lcmtypes::robot_link_url(url, 0, &link0));
  REQUIRE(lcmtypes::robot_link_url(url, 1, &link1));
  CHECK(link0 == "udpm://239.255.76.67:" + std::to_string(port + 1) + "?ttl=0");
  CHECK(link1 == "udpm://239.255.76.67:" + std::to_string(port + 2) + "?ttl=0");
  std::string error;
  FormationRobotConfig config;
  auto robot0 = FormationRobot::create(config, &error);
  auto robot1 = FormationRobot::create(config, &error);
  rl::RobotHostConfig c0;
  c0.lcm_url = url;
  c0.id = 0;
  c0.status_period_s = 0.0;
  rl::RobotHostConfig c1 = c0;
  c1.id = 1;
  auto host0 = rl::RobotHost::create(*robot0, c0, &error);
  REQUIRE(host0);
  auto host1 = rl::RobotHost::create(*robot1, c1, &error);
  REQUIRE(host1);
  ::lcm::LCM team(url), on0(link0), on1(link1);
  LinkPeer peer0, peer1, team_peer;
  on0.subscribe(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::command), &LinkPeer::on_command, &peer0);
  on1.subscribe(lcmtypes::robot_channel(1, lcmtypes::RobotChannel::command), &LinkPeer::on_command, &peer1);
  team.subscribe(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::command).data(), &LinkPeer::on_command,
                 &team_peer);
  auto perception_of = [](std::int32_t id, std::int64_t tick) {
    Perception p = perception_at(0.1 * static_cast<double>(tick));
    p.robot_id = id;
    lcmt_perception m;
    rl::to_message(p, m);
    m.tick = tick;
    return m;
  };
  const std::string channel0 = lcmtypes::robot_channel(0, lcmtypes::RobotChannel::perception);
  const std::string channel1 = lcmtypes::robot_channel(1, lcmtypes::RobotChannel::perception);
  // Robot 0's perception on the run's port, and on robot 1's link port: robot 0 is bound to neither.
  const lcmt_perception for0 = perception_of(0, 0);
  team.publish(channel0, &for0);
  on1.publish(channel0, &for0);
  // Each robot's own, on its own link port.
  const lcmt_perception for1 = perception_of(1, 0);
  on1.publish(channel1, &for1);
  // Up to 2 s for loopback multicast; no timing is asserted.
  for (int i = 0; i < 200 && host1->stats().commands < 1; ++i) {
    host0->spin_once(5);
    host1->spin_once(5);
  }
  for (int i = 0; i < 20; ++i) host0->spin_once(5);
  CHECK(host0->stats().perceptions == 0);
  CHECK(host1->stats().perceptions == 1);
  CHECK(host1->stats().commands == 1);
  on0.publish(channel0, &for0);
  for (int i = 0; i < 200 && host0->stats().commands < 1; ++i) host0->spin_once(5);
  CHECK(host0->stats().perceptions == 1);
  CHECK(host0->stats().commands == 1);
  CHECK(host1->stats().perceptions == 1);
  // The commands went back on each robot's link, not on the run's port.
  for (int i = 0; i < 200 && (peer0.heard.empty() || peer1.heard.empty()); ++i) {
    on0.handleTimeout(5);
    on1.handleTimeout(5);
  }
  while (team.handleTimeout(20) > 0) {
  }
  CHECK(peer0.heard == std::vector<std::int32_t>{0});
  CHECK(peer1.heard == std::vector<std::int32_t>{1});
  CHECK(team_peer.heard.empty());
}

TEST_CASE("a robot's link URL is the run's udpm port + 1 + its id, and the run's own LCM otherwise") {
  std::string link;
  CHECK(lcmtypes::robot_link_url("udpm://239.255.76.67:7667?ttl=0", 3, &link));
  CHECK(link == "udpm://239.255.76.67:7671?ttl=0");
  CHECK(lcmtypes::robot_link_url("udpm://239.255.76.67:40000", 0, &link));
  CHECK(link == "udpm://239.255.76.67:40001");
  CHECK(lcmtypes::robot_link_url("memq://", 3, &link));
  CHECK(link.empty());  // memq: the run's own instance
  CHECK_FALSE(lcmtypes::robot_link_url("udpm://239.255.76.67:65535?ttl=0", 0, &link));
  CHECK_FALSE(lcmtypes::robot_link_url("udpm://239.255.76.67:7667", -1, &link));
  CHECK_FALSE(lcmtypes::robot_link_url("udpm://239.255.76.67?ttl=0", 0, &link));
  CHECK_FALSE(lcmtypes::robot_link_url("udpm://239.255.76.67:76x7", 0, &link));
}

TEST_CASE("robot host counts and drops malformed perceptions") {
  Fixture f;
  const std::string channel = lcmtypes::robot_channel(3, lcmtypes::RobotChannel::perception);
  const std::vector<std::uint8_t> garbage{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  f.bus.publish(channel, garbage.data(), static_cast<unsigned>(garbage.size()));
  // A truncated real message.
  lcmt_perception m;
  rl::to_message(perception_at(0), m);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  f.bus.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size() / 2));
  f.host->spin_once(0);
  CHECK(f.host->stats().malformed == 2);
  CHECK(f.host->stats().commands == 0);
}

TEST_CASE("robot host counts and drops a perception with a value out of range, and steps on the next good one") {
  Fixture f;
  Perception bad = perception_at(0);
  bad.pose.position_m = Vec2(std::numeric_limits<double>::quiet_NaN(), 20);
  f.send(bad);
  Perception far = perception_at(0);
  far.obstacles[0].radius_m = -2.0;
  f.send(far);
  f.host->spin_once(0);
  CHECK(f.host->stats().malformed == 2);
  CHECK(f.host->stats().perceptions == 0);
  f.deliver();
  CHECK(f.peer.commands.empty());
  f.send(perception_at(0.1));
  f.host->spin_once(0);
  CHECK(f.host->stats().perceptions == 1);
  f.deliver();
  CHECK(f.peer.commands.size() == 1);
}

TEST_CASE("robot host applies parameter changes addressed to it or to all, and refuses bad ones") {
  Fixture f;
  auto send = [&](std::int32_t target, const char* key, double value) {
    lcmt_parameter_change c{};
    c.target_robot_id = target;
    c.kind = lcmt_parameter_change::KIND_KEY_VALUE;
    c.key = key;
    c.value = value;
    f.bus.publish(std::string(lcmtypes::kParamsChannel), &c);
    f.host->spin_once(0);
  };
  send(3, "navigation_noise_gain", 0.4);
  CHECK(f.robot->parameters().get("navigation_noise_gain") == 0.4);
  send(lcmt_parameter_change::ALL_ROBOTS, "navigation_noise_gain", 0.2);
  CHECK(f.robot->parameters().get("navigation_noise_gain") == 0.2);
  send(9, "navigation_noise_gain", 0.9);  // someone else's
  CHECK(f.robot->parameters().get("navigation_noise_gain") == 0.2);
  send(3, "no_such_key", 1.0);
  CHECK(f.host->stats().parameter_changes == 2);
  CHECK(f.host->stats().refused_parameter_changes == 1);
  // The status reports every parameter as the robot has it now.
  f.host->publish_status();
  f.deliver();
  REQUIRE(!f.peer.statuses.empty());
  const lcmt_robot_status& s = f.peer.statuses.back();
  REQUIRE(s.num_parameters == static_cast<std::int32_t>(f.robot->parameters().parameters().size()));
  const auto at = std::find(s.parameter_keys.begin(), s.parameter_keys.end(), "navigation_noise_gain");
  REQUIRE(at != s.parameter_keys.end());
  CHECK(s.parameter_values[static_cast<std::size_t>(at - s.parameter_keys.begin())] == 0.2);
}

TEST_CASE("robot host says which parameter changes it refuses and why, and reports its traits and their positions") {
  std::string error;
  auto robot = FormationRobot::create({}, &error);
  REQUIRE(robot);
  Personality personality;
  personality.sliders.push_back({"Aggressiveness", {{"navigation_move_to_goal_gain", 0.8, 1.0}}, 0.5});
  ::lcm::LCM bus{"memq://"};
  Peer peer;
  rl::RobotHostConfig config;
  config.id = 3;
  config.shared_lcm = &bus;
  config.status_period_s = 0.0;
  config.personality = &personality;
  auto host = rl::RobotHost::create(*robot, config, &error);
  REQUIRE(host);
  bus.subscribe(std::string(lcmtypes::kParamsRefusedChannel), &Peer::on_refusal, &peer);
  bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::status), &Peer::on_status, &peer);
  auto send = [&](std::int8_t kind, const char* name, double value, std::int64_t utime) {
    lcmt_parameter_change c{};
    c.utime = utime;
    c.target_robot_id = lcmt_parameter_change::ALL_ROBOTS;
    c.kind = kind;
    (kind == lcmt_parameter_change::KIND_SLIDER ? c.slider_title : c.key) = name;
    (kind == lcmt_parameter_change::KIND_SLIDER ? c.slider_position : c.value) = value;
    bus.publish(std::string(lcmtypes::kParamsChannel), &c);
    host->spin_once(0);
    while (bus.handleTimeout(0) > 0) {}
  };
  send(lcmt_parameter_change::KIND_KEY_VALUE, "no_such_key", 1.0, 11);
  send(lcmt_parameter_change::KIND_SLIDER, "Timidity", 0.2, 12);
  send(lcmt_parameter_change::KIND_SLIDER, "aggressiveness", 0.75, 13);
  REQUIRE(peer.refusals.size() == 2);
  CHECK(peer.refusals[0].robot_id == 3);
  CHECK(peer.refusals[0].change_utime == 11);
  CHECK(peer.refusals[0].change == "param no_such_key 1");
  CHECK(peer.refusals[0].reason == "unknown parameter no_such_key");
  CHECK(peer.refusals[1].change == "personality Timidity 0.2");
  CHECK(peer.refusals[1].reason == "unknown personality slider 'Timidity'");
  CHECK(robot->parameters().get("navigation_move_to_goal_gain") == Approx(1.2));
  host->publish_status();
  while (bus.handleTimeout(0) > 0) {}
  REQUIRE(!peer.statuses.empty());
  const lcmt_robot_status& s = peer.statuses.back();
  REQUIRE(s.num_traits == 1);
  CHECK(s.traits[0].name == "Aggressiveness");
  CHECK(s.traits[0].position == 0.75);
  CHECK(s.traits[0].keys == std::vector<std::string>{"navigation_move_to_goal_gain"});
}

TEST_CASE("robot host announces birth and death and stops on the simulator's QUIT") {
  Fixture f;
  std::atomic<bool> stop{false};
  lcmt_sim_control quit{};
  quit.op = lcmt_sim_control::OP_QUIT;
  f.bus.publish(std::string(lcmtypes::kSimControlChannel), &quit);
  CHECK(f.host->run(stop) == 0);
  CHECK(f.host->quit_requested());
  while (f.bus.handleTimeout(0) > 0) {
  }
  REQUIRE(f.peer.births.size() == 1);
  CHECK(f.peer.births[0].robot_id == 3);
  CHECK(f.peer.births[0].name == "formation_robot");
  REQUIRE(f.peer.deaths.size() == 1);
  CHECK(f.peer.deaths[0].reason == "quit");
}

TEST_CASE("perception, mission step and command convert to their messages and back exactly") {
  Perception p = perception_at(12.345678901234567);
  ObjectReading can;
  can.id = 8;
  can.kind = "can";
  can.colour = "red";
  can.offset_m = Vec2(0.1, 1.0 / 3.0);
  p.objects.push_back(can);
  p.holding_object_id = 2;
  p.holding_kind = "flag";
  p.teleop.active = true;
  p.teleop.vector = Vec2(0.3, -0.4);
  p.mission.step_label = "2a";
  p.mission.technique = "bounding";
  lcmt_perception m;
  rl::to_message(p, m);
  Perception back;
  rl::from_message(m, back);
  CHECK(back.time_s == p.time_s);
  CHECK(back.pose.position_m == p.pose.position_m);
  REQUIRE(back.obstacles.size() == 1);
  CHECK(back.obstacles[0].offset_m == p.obstacles[0].offset_m);
  REQUIRE(back.teammates.size() == 1);
  CHECK(back.teammates[0].id == 4);
  REQUIRE(back.objects.size() == 1);
  CHECK(back.objects[0].kind == Label("can"));
  CHECK(back.objects[0].offset_m == p.objects[0].offset_m);
  CHECK(back.holding_kind == Label("flag"));
  CHECK(back.teleop.vector == p.teleop.vector);
  CHECK(back.mission.formation == FormationShape::wedge);
  CHECK(back.mission.unit_members.size() == 2);
  CHECK(back.mission.step_label == Label("2a"));
  CHECK(back.mission.technique == Label("bounding"));

  Command c;
  c.mode = CommandMode::steer_speed;
  c.steer_rad = -0.2;
  c.speed_mps = 3.5;
  c.action = Action::pick_up;
  c.fsa_state = 2;
  c.fsa_state_name = "Pick_up_can";
  lcmt_command cm;
  rl::to_message(c, 5, 1.5, 7, cm);
  CHECK(cm.perception_time_s == 1.5);
  CHECK(cm.perception_tick == 7);
  Command cb;
  rl::from_message(cm, cb);
  CHECK(cb.mode == CommandMode::steer_speed);
  CHECK(cb.steer_rad == -0.2);
  CHECK(cb.action == Action::pick_up);
  CHECK(cb.fsa_state_name == Label("Pick_up_can"));
  cm.mode = 42;  // from a newer peer
  rl::from_message(cm, cb);
  CHECK(cb.mode == CommandMode::velocity);
}

TEST_CASE("robot host reports where the robot was and which step it carried out in its status") {
  Fixture f;
  // Before any step: nothing stepped on yet.
  f.host->publish_status();
  f.deliver();
  REQUIRE(f.peer.statuses.size() == 1);
  CHECK(f.peer.statuses[0].robot_id == 3);
  CHECK(f.peer.statuses[0].loop.cycles == 0);
  CHECK(f.peer.statuses[0].mission_step_index == -1);
  CHECK(f.peer.statuses[0].mission_step_label.empty());
  CHECK(f.peer.statuses[0].fsa_state == -1);

  Perception p = perception_at(4.25);
  p.pose.position_m = Vec2(112.5, -7.25);
  p.pose.heading_rad = 0.625;
  p.speed_mps = 1.75;
  p.mission.step_index = 4;
  p.mission.step_label = "2a";
  f.send(p);
  f.host->spin_once(0);
  f.deliver();
  f.host->publish_status();
  f.deliver();
  REQUIRE(f.peer.statuses.size() == 2);
  const lcmt_robot_status& s = f.peer.statuses[1];
  CHECK(s.robot_id == 3);
  CHECK(s.pose.position_m.x == 112.5);
  CHECK(s.pose.position_m.y == -7.25);
  CHECK(s.pose.heading_rad == 0.625);
  CHECK(s.speed_mps == 1.75);
  CHECK(s.perception_time_s == 4.25);  // exactly the perception's time
  CHECK(s.mission_step_index == 4);
  CHECK(s.mission_step_label == "2a");
  // The formation robot has no FSA: its commands carry -1, and so does its status.
  REQUIRE(f.peer.commands.size() == 1);
  CHECK(s.fsa_state == f.peer.commands[0].fsa_state);
  CHECK(s.fsa_state == -1);
  CHECK(s.fsa_state_name.empty());
  CHECK(s.num_active_behaviors == 0);
  CHECK(s.loop.cycles == 1);
  CHECK(s.loop.rate_hz == 10.0);
  CHECK(f.host->stats().statuses == 2);
}

TEST_CASE("robot host publishes its status on its own while it spins, and not at all with a period of 0") {
  Fixture periodic(1e-6);
  // The first status is due at once; later ones every microsecond of wall time. Spin
  // until two have gone out (a bound, not a timing claim).
  for (int i = 0; i < 100000 && periodic.host->stats().statuses < 2; ++i) periodic.host->spin_once(0);
  periodic.deliver();
  CHECK(periodic.host->stats().statuses >= 2);
  CHECK(periodic.peer.statuses.size() == periodic.host->stats().statuses);

  Fixture silent(0.0);
  for (int i = 0; i < 1000; ++i) silent.host->spin_once(0);
  silent.deliver();
  CHECK(silent.host->stats().statuses == 0);
  CHECK(silent.peer.statuses.empty());
}

TEST_CASE("robot host refuses a negative status period") {
  ::lcm::LCM bus{"memq://"};
  std::string error;
  auto robot = FormationRobot::create(FormationRobotConfig{}, &error);
  REQUIRE(robot);
  rl::RobotHostConfig config;
  config.id = 1;
  config.shared_lcm = &bus;
  config.status_period_s = -0.5;
  CHECK_FALSE(rl::RobotHost::create(*robot, config, &error));
  CHECK(error == "robot.status_period_s = -0.500000: must be >= 0 (0: no status)");
}

TEST_CASE("heartbeats and status follow the injected wall clock, whether or not perceptions come") {
  ::lcm::LCM bus("memq://");
  std::string error;
  auto robot = FormationRobot::create({}, &error);
  exec::ManualClock wall(5'000'000'000);
  rl::RobotHostConfig config;
  config.id = 3;
  config.shared_lcm = &bus;
  config.heartbeat_period_s = 1.0;
  config.status_period_s = 0.25;
  config.wall_clock = &wall;
  auto host = rl::RobotHost::create(*robot, config, &error);
  REQUIRE(host);
  Peer peer;
  bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::status), &Peer::on_status, &peer);
  // 3 s of wall time in 50 ms steps, no perception at all (a paused simulator).
  for (int i = 0; i < 60; ++i) {
    wall.advance(50'000'000);
    host->spin_once(0);
    while (bus.handleTimeout(0) > 0) {
    }
  }
  // The first of each at the start, then one a period.
  CHECK(host->stats().heartbeats == 4);
  CHECK(host->stats().statuses == 13);
  REQUIRE(peer.statuses.size() == 13);
  CHECK(peer.statuses.back().loop.cycles == 0);  // no step yet: no pose to report
}

TEST_CASE("a heartbeat period that is not a whole multiple of the status period is refused") {
  ::lcm::LCM bus("memq://");
  std::string error;
  auto robot = FormationRobot::create({}, &error);
  rl::RobotHostConfig config;
  config.shared_lcm = &bus;
  config.heartbeat_period_s = 0.3;
  config.status_period_s = 0.2;
  CHECK_FALSE(rl::RobotHost::create(*robot, config, &error));
  CHECK(error == "robot.heartbeat_period_s = 0.300000: must be a whole multiple of robot.status_period_s = 0.200000");
}

namespace {

// A device a test faults and clears by hand.
struct FakeHardware final : rl::RobotHardware {
  bool fault = false;
  bool faulted(std::string* why) const override {
    if (fault && why) *why = "base on /dev/ttyS0: the line is gone";
    return fault;
  }
};

// A real-time host on a hand-stepped wall clock (heartbeat 1 s, status 0.5 s), its
// births, deaths and statuses heard by `peer`.
struct ClockedHost {
  ::lcm::LCM bus{"memq://"};
  exec::ManualClock wall{1'000'000'000};
  std::unique_ptr<FormationRobot> robot;
  std::unique_ptr<rl::RobotHost> host;
  Peer peer;
  ClockedHost(const rl::RobotHardware* hardware, double console_timeout_s) {
    std::string error;
    robot = FormationRobot::create({}, &error);
    rl::RobotHostConfig config;
    config.id = 3;
    config.shared_lcm = &bus;
    config.lockstep = false;
    config.heartbeat_period_s = 1.0;
    config.status_period_s = 0.5;
    config.wall_clock = &wall;
    config.hardware = hardware;
    config.console_timeout_s = console_timeout_s;
    host = rl::RobotHost::create(*robot, config, &error);
    REQUIRE(host);
    bus.subscribe(std::string(lcmtypes::kBirthChannel), &Peer::on_birth, &peer);
    bus.subscribe(std::string(lcmtypes::kDeathChannel), &Peer::on_death, &peer);
    bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::status), &Peer::on_status, &peer);
  }
  // `tenths` tenths of a second on the wall clock, the host spun at each.
  void spin_for(int tenths) {
    for (int i = 0; i < tenths; ++i) {
      wall.advance(100'000'000);
      host->spin_once(0);
      while (bus.handleTimeout(0) > 0) {
      }
    }
  }
};

}  // namespace

TEST_CASE("a robot whose device faults announces its death and keeps silent, and is born again when it clears") {
  FakeHardware device;
  ClockedHost h(&device, 0.0);
  auto& host = h.host;
  auto& peer = h.peer;
  auto spin_for = [&h](int tenths) { h.spin_for(tenths); };
  host->announce_birth();
  spin_for(10);
  const auto statuses = peer.statuses.size();
  CHECK(statuses > 0);
  CHECK_FALSE(host->suspended());

  device.fault = true;
  spin_for(20);
  REQUIRE(peer.deaths.size() == 1);
  CHECK(peer.deaths[0].reason == "fault: base on /dev/ttyS0: the line is gone");
  CHECK(host->suspended());
  CHECK(host->stats().hardware_faults == 1);
  CHECK(peer.statuses.size() == statuses);  // silent
  const auto heartbeats = host->stats().heartbeats;

  device.fault = false;
  spin_for(10);
  CHECK_FALSE(host->suspended());
  CHECK(peer.births.size() == 2);
  CHECK(peer.statuses.size() > statuses);
  CHECK(host->stats().heartbeats > heartbeats);
  CHECK(peer.deaths.size() == 1);
}

namespace {

// A console's mission step on robot 3's own channel.
void console_step(::lcm::LCM& bus) {
  lcmt_mission_step step{};
  step.step_index = 1;
  step.unit_name = "pair";
  bus.publish(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::mission), &step);
}

}  // namespace

TEST_CASE("a simulated robot whose console goes silent announces it and quits, before any console it waits") {
  ClockedHost h(nullptr, 5.0);
  auto& host = h.host;
  auto& peer = h.peer;
  auto& bus = h.bus;
  auto spin_for = [&h](int tenths) { h.spin_for(tenths); };
  spin_for(100);  // 10 s, no console yet: nothing to miss
  CHECK_FALSE(host->quit_requested());
  console_step(bus);
  spin_for(45);
  console_step(bus);  // heard again before 5 s
  spin_for(45);
  CHECK_FALSE(host->quit_requested());
  spin_for(10);
  CHECK(host->quit_requested());
  CHECK(host->console_silent());
  CHECK(host->stats().console_silences == 1);
  REQUIRE(peer.deaths.size() == 1);
  CHECK(peer.deaths[0].reason == "console silent for 5 s");
}

TEST_CASE("a robot on hardware whose console goes silent stops stepping and waits, and goes on when it is back") {
  FakeHardware device;
  ClockedHost h(&device, 2.0);
  auto& host = h.host;
  auto& peer = h.peer;
  auto& bus = h.bus;
  auto spin_for = [&h](int tenths) { h.spin_for(tenths); };
  console_step(bus);
  spin_for(25);
  CHECK(host->console_silent());
  CHECK_FALSE(host->quit_requested());
  REQUIRE(peer.deaths.size() == 1);
  CHECK(peer.deaths[0].reason == "console silent for 2 s: stopped, waiting for it");
  const auto heartbeats = host->stats().heartbeats;
  spin_for(30);
  CHECK(host->stats().heartbeats > heartbeats);  // still there, for a console to find
  console_step(bus);
  spin_for(1);
  CHECK_FALSE(host->console_silent());
  CHECK(peer.births.size() == 1);
}

TEST_CASE("with a team key the robot host takes only signed parameter changes and controls, and reports the rest") {
  ::lcm::LCM bus("memq://");
  Peer peer;
  std::string error;
  auto robot = FormationRobot::create({}, &error);
  rl::TeamKey key, other;
  for (std::size_t i = 0; i < key.bytes.size(); ++i) {
    key.bytes[i] = static_cast<std::uint8_t>(i);
    other.bytes[i] = static_cast<std::uint8_t>(i + 1);
  }
  rl::RobotHostConfig config;
  config.id = 3;
  config.shared_lcm = &bus;
  config.status_period_s = 0.0;
  config.team_key = &key;
  std::vector<std::string> log;
  config.auth_log = [&log](const std::string& line) { log.push_back(line); };
  auto host = rl::RobotHost::create(*robot, config, &error);
  REQUIRE(host);
  bus.subscribe(lcmtypes::robot_channel(3, lcmtypes::RobotChannel::status), &Peer::on_status, &peer);
  lcmt_parameter_change change{};
  change.target_robot_id = lcmt_parameter_change::ALL_ROBOTS;
  change.kind = lcmt_parameter_change::KIND_KEY_VALUE;
  change.key = "navigation_noise_gain";
  const std::string params(lcmtypes::kParamsChannel);
  const auto before = robot->parameters().get("navigation_noise_gain");
  // Unsigned, as a console without the key sends it: refused.
  change.value = 0.7;
  bus.publish(params, &change);
  host->spin_once(0);
  CHECK(robot->parameters().get("navigation_noise_gain") == before);
  // Signed with another key: forged.
  rl::CommandSender stranger(bus, &other, "stranger");
  REQUIRE(stranger.publish(params, change));
  host->spin_once(0);
  CHECK(robot->parameters().get("navigation_noise_gain") == before);
  // Signed with the team's: applied.
  rl::CommandSender console(bus, &key, "console");
  change.value = 0.3;
  REQUIRE(console.publish(params, change));
  host->spin_once(0);
  CHECK(robot->parameters().get("navigation_noise_gain") == 0.3);
  // An unsigned QUIT is no QUIT; a signed one is.
  lcmt_sim_control quit{};
  quit.op = lcmt_sim_control::OP_QUIT;
  const std::string control(lcmtypes::kSimControlChannel);
  bus.publish(control, &quit);
  host->spin_once(0);
  CHECK_FALSE(host->quit_requested());
  REQUIRE(console.publish(control, quit));
  host->spin_once(0);
  CHECK(host->quit_requested());
  CHECK(host->stats().auth == rl::AuthCounts{2, 2, 1, 0});
  CHECK(host->stats().parameter_changes == 1);
  host->publish_status();
  while (bus.handleTimeout(0) > 0) {
  }
  REQUIRE(!peer.statuses.empty());
  const lcmt_auth_stats& reported = peer.statuses.back().auth;
  CHECK(reported.accepted == 2);
  CHECK(reported.unsigned_refused == 2);
  CHECK(reported.forged == 1);
  CHECK(reported.replayed == 0);
  REQUIRE(log.size() == 3);
  CHECK(log[0] == "refused an unsigned message on COHORT/PARAMS");
  CHECK(log[1] == "refused a forged message on COHORT/PARAMS");
  CHECK(log[2] == "refused an unsigned message on COHORT/SIM/CONTROL");
}

TEST_CASE("without a team key the robot host's status reports no authentication counts") {
  Fixture f;
  f.host->publish_status();
  f.deliver();
  REQUIRE(!f.peer.statuses.empty());
  const lcmt_auth_stats& reported = f.peer.statuses.back().auth;
  CHECK(reported.accepted == 0);
  CHECK(reported.unsigned_refused == 0);
  CHECK(f.host->stats().auth == rl::AuthCounts{});
}
