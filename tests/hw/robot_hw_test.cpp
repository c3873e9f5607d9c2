// A robot executable (the scouts, unchanged) driving an emulated Nomad 150 with
// `--hw nomad150:DEVICE`, its real driver on a real pty: it carries out a mission step
// on the base, and a line pulled out makes it report itself lost (a death with the
// fault) without a crash; plugged in again, it is born again and goes on.
#include "child_process.hpp"
#include "own_lcm_url.hpp"
#include "emulator_fixture.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/mission_step.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <filesystem>
#include <unistd.h>

using namespace cohort;
using cohort::hw::test::eventually;
using cohort::hw::test::RunningEmulator;
using cohort::test::ChildProcess;

namespace {

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cohort_hw_robot_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

// What the test hears of the robot on LCM.
struct Heard {
  int births = 0;
  std::vector<std::string> deaths;
  int statuses = 0;
  runtime::Pose2 pose;
  void on_birth(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_birth*) { ++births; }
  void on_death(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_death* m) { deaths.push_back(m->reason); }
  void on_status(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_status* m) {
    if (m->loop.cycles <= 0) return;
    ++statuses;
    pose = runtime::lcm::from_message(m->pose);
  }
};

class Bus {
 public:
  explicit Bus(const std::string& url) : lcm_(url) {
    lcm_.subscribe(std::string(lcmtypes::kBirthChannel), &Heard::on_birth, &heard);
    lcm_.subscribe(std::string(lcmtypes::kDeathChannel), &Heard::on_death, &heard);
    lcm_.subscribe(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::status), &Heard::on_status, &heard);
  }
  bool good() { return lcm_.good(); }
  // Takes what arrives for a while.
  void spin() {
    while (lcm_.handleTimeout(10) > 0) {
    }
  }
  // Sends robot 0 a step: MOVETO `goal_m` alone.
  void send_moveto(const runtime::Vec2& goal_m) {
    runtime::MissionStep step;
    step.step_index = 1;
    step.command = runtime::MissionCommand::moveto;
    step.has_goal = true;
    step.goal_m = goal_m;
    step.success_radius_m = 0.5;
    step.unit_members.push_back(0);
    lcmt_mission_step m;
    runtime::lcm::to_message(step, m);
    m.unit_name = "solo";
    lcm_.publish(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::mission), &m);
  }
  Heard heard;

 private:
  ::lcm::LCM lcm_;
};

hw::emulator::EmulatorConfig one_base(const std::string& link) {
  hw::emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(30.0);
  hw::emulator::EmulatedRobotConfig r;
  r.base.start.position_m = {2.0, 1.0};
  r.link_path = link;
  c.robots.push_back(r);
  return c;
}

}  // namespace

TEST_CASE("a robot executable with --hw nomad150 drives the emulated base to its step's goal") {
  const std::string dir = temp_dir();
  RunningEmulator emu(one_base(dir + "/nomad0"));
  REQUIRE(emu.ok());
  const std::string url = cohort::hw::test::own_lcm_url(0);
  Bus bus(url);
  REQUIRE(bus.good());
  // The scouts as the original robot (no avoid-past, whose "been here" pushes a base
  // as slow as a Nomad off its way), without their wander, arriving within 0.5 m.
  ChildProcess robot({SCOUTS_PATH, "--id", "0", "--lcm-url", url, "--param", "navigation_avoid_past_gain=0", "--param",
                      "navigation_noise_gain=0", "--param", "move_to_goal_success_radius=0.5", "--hw",
                      "nomad150:" + dir + "/nomad0,x=2,y=1,heading=0"},
                     dir + "/robot.txt");
  REQUIRE(eventually([&] {
    bus.spin();
    return bus.heard.births == 1;
  }));
  const runtime::Vec2 goal(6.0, 4.0);
  const bool arrived = eventually([&] {
    bus.send_moveto(goal);
    bus.spin();
    return (emu->snapshot(0).pose.position_m - goal).norm() < 1.0;
  }, 120.0);
  const auto snap = emu->snapshot(0);
  INFO("base at (" << snap.pose.position_m.x() << ", " << snap.pose.position_m.y() << "), " << snap.base.requests
                   << " requests, " << snap.base.naks << " naks; robot said:\n" << robot.output());
  REQUIRE(arrived);
  // The pose the robot reports is the base's.
  REQUIRE(eventually([&] {
    bus.spin();
    return bus.heard.statuses > 0 && (bus.heard.pose.position_m - emu->snapshot(0).pose.position_m).norm() < 0.2;
  }));
  robot.signal(SIGTERM);
  CHECK(robot.wait(std::chrono::seconds(10)) == 0);
  INFO(robot.output());
  // Left safe: the server's last act is a stop.
  REQUIRE(eventually([&] { return emu->snapshot(0).state.translation_tenth_in_s == 0; }));
  CHECK(emu->snapshot(0).base.naks == 0);
}

TEST_CASE("an unplugged base makes its robot report itself lost, and plugged in again the robot goes on") {
  const std::string dir = temp_dir();
  const std::string link = dir + "/nomad_unplug";
  RunningEmulator emu(one_base(link));
  REQUIRE(emu.ok());
  const std::string url = cohort::hw::test::own_lcm_url(1);
  Bus bus(url);
  REQUIRE(bus.good());
  ChildProcess robot({SCOUTS_PATH, "--id", "0", "--lcm-url", url, "--hw", "nomad150:" + link}, dir + "/robot2.txt");
  REQUIRE(eventually([&] {
    bus.spin();
    return bus.heard.births == 1 && bus.heard.statuses > 0;
  }));
  emu->unplug(0);
  REQUIRE(eventually([&] {
    bus.spin();
    return !bus.heard.deaths.empty();
  }));
  CHECK(bus.heard.deaths[0] == "fault: nomad150 on " + link + ": the line is gone");
  // Silent while lost: no status goes out.
  bus.spin();
  const int statuses = bus.heard.statuses;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  bus.spin();
  CHECK(bus.heard.statuses == statuses);
  CHECK(waitpid(robot.pid(), nullptr, WNOHANG) == 0);  // still running
  std::string error;
  REQUIRE(emu->plug(0, &error));
  REQUIRE(eventually([&] {
    bus.spin();
    return bus.heard.births == 2 && bus.heard.statuses > statuses;
  }));
  robot.signal(SIGTERM);
  CHECK(robot.wait(std::chrono::seconds(10)) == 0);
  bus.spin();
  CHECK(bus.heard.deaths.size() == 2);
  CHECK(bus.heard.deaths.back() == "stopped");
}

TEST_CASE("a robot executable refuses --hw it does not have, or a device it cannot open") {
  const std::string dir = temp_dir();
  ChildProcess unknown({SCOUTS_PATH, "--id", "0", "--hw", "denning:/dev/ttyS0"}, dir + "/unknown.txt");
  CHECK(unknown.wait(std::chrono::seconds(10)) == 2);
  CHECK(unknown.output().find("--hw: no hardware 'denning' in this executable (it has nomad150, hummer)") != std::string::npos);
  ChildProcess missing({SCOUTS_PATH, "--id", "0", "--hw", "nomad150:" + dir + "/none"}, dir + "/missing.txt");
  CHECK(missing.wait(std::chrono::seconds(10)) == 2);
  CHECK(missing.output().find("--hw nomad150: " + dir + "/none: cannot open: No such file or directory") !=
        std::string::npos);
  ChildProcess bad({SCOUTS_PATH, "--id", "0", "--hw", "nomad150:/dev/null,frob=1"}, dir + "/bad.txt");
  CHECK(bad.wait(std::chrono::seconds(10)) == 2);
  CHECK(bad.output().find("'frob': no such setting") != std::string::npos);
}
