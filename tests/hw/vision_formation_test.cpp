// A team on emulated Nomads keeps a leader-referenced formation from vision alone: the
// followers' drivers take no teammate positions over LCM (teammates=vision), only what
// their Cognachrome boards see of the leader's coloured tape. The robot executables
// are the scouts, unchanged; the mission step comes over LCM as the console sends it.
#include "child_process.hpp"
#include "own_lcm_url.hpp"
#include "emulator_fixture.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"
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

// What the followers perceive of their teammates.
struct Seen {
  int births = 0;
  std::uint64_t perceptions_with_leader = 0;
  std::uint64_t status_like_readings = 0;  // a teammate with a heading or speed: not from a camera
  void on_birth(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_birth*) { ++births; }
  void on_perception(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_perception* p) {
    for (const auto& t : p->teammates) {
      if (t.id == 0) ++perceptions_with_leader;
      if (t.speed_mps != 0.0 || t.heading_rad != 0.0) ++status_like_readings;
    }
  }
};

}  // namespace

TEST_CASE("a team on emulated Nomads keeps a leader-referenced column from vision alone") {
  const auto dir = (std::filesystem::temp_directory_path() / ("cohort_vision_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  hw::emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(40.0);
  c.camera.channel_colours[0] = "orange";
  c.camera.fov_rad = runtime::deg_to_rad(90.0);
  // The leader 2 m ahead of the follower, both facing east.
  const runtime::Vec2 starts[2] = {{0.0, 0.0}, {-2.0, 0.0}};
  for (int i = 0; i < 2; ++i) {
    hw::emulator::EmulatedRobotConfig r;
    r.base.start.position_m = starts[i];
    r.link_path = dir + "/nomad" + std::to_string(i);
    r.vision = true;
    r.vision_link_path = dir + "/vision" + std::to_string(i);
    c.robots.push_back(r);
  }
  c.robots[0].tape = "orange";
  RunningEmulator emu(c);
  REQUIRE(emu.ok());

  const std::string url = cohort::hw::test::own_lcm_url(0);
  ::lcm::LCM bus(url);
  REQUIRE(bus.good());
  Seen seen;
  bus.subscribe(std::string(lcmtypes::kBirthChannel), &Seen::on_birth, &seen);
  // Robot 1's perceptions, on its link port (its driver's and its host's only).
  std::string link1;
  REQUIRE(lcmtypes::robot_link_url(url, 1, &link1));
  ::lcm::LCM link(link1);
  REQUIRE(link.good());
  link.subscribe(lcmtypes::robot_channel(1, lcmtypes::RobotChannel::perception), &Seen::on_perception, &seen);
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int i = 0; i < 2; ++i) {
    // Every robot's teammates come from its camera alone: channel a is the leader's tape.
    std::string hw = "nomad150:" + dir + "/nomad" + std::to_string(i) + ",x=" + std::to_string(starts[i].x()) +
                     ",y=0,heading=0,vision=" + dir + "/vision" + std::to_string(i) +
                     ",fov=90,a=orange,a_robot=0,teammates=vision";
    if (i == 0) hw += ",max_speed=0.25";  // the leader slower than its follower can go
    // Room-sized ranges (the sonars see the other robot as an obstacle, as they would),
    // each set after what it must stay above;
    // the follower goes by its station alone, the leader by the goal.
    std::vector<std::string> argv{SCOUTS_PATH, "--id", std::to_string(i), "--lcm-url", url, "--hw", hw};
    for (const char* p : {"navigation_avoid_past_gain=0", "navigation_noise_gain=0", "move_to_goal_success_radius=0.5",
                          "formation_spacing=2", "formation_dead_zone_radius=0.3", "formation_saturation_length=2",
                          "navigation_avoid_robot_min_range=0.5", "navigation_avoid_robot_sphere=1",
                          "avoid_obstacle_safety_margin=0.2", "avoid_obstacle_sphere=1"})
      argv.insert(argv.end(), {"--param", p});
    if (i == 1) argv.insert(argv.end(), {"--param", "navigation_move_to_goal_gain=0"});
    robots.push_back(std::make_unique<ChildProcess>(argv, dir + "/robot" + std::to_string(i) + ".txt"));
  }
  REQUIRE(eventually([&] {
    while (bus.handleTimeout(10) > 0) {
    }
    return seen.births == 2;
  }));

  // MOVETO 10 m east in column, the leader the reference.
  runtime::MissionStep step;
  step.step_index = 1;
  step.command = runtime::MissionCommand::moveto;
  step.has_goal = true;
  step.goal_m = {10.0, 0.0};
  step.formation = runtime::FormationShape::column;
  step.reference = runtime::FormationReference::leader;
  step.unit_members.push_back(0);
  step.unit_members.push_back(1);
  lcmt_mission_step message;
  runtime::lcm::to_message(step, message);
  message.unit_name = "pair";
  double worst_gap_m = 0.0;
  const bool arrived = eventually([&] {
    for (int i = 0; i < 2; ++i) bus.publish(lcmtypes::robot_channel(i, lcmtypes::RobotChannel::mission), &message);
    while (bus.handleTimeout(10) > 0) {
    }
    while (link.handleTimeout(0) > 0) {
    }
    const auto leader = emu->snapshot(0).pose.position_m;
    const auto follower = emu->snapshot(1).pose.position_m;
    // The follower's station: 2 m behind the leader, on the way east.
    worst_gap_m = std::max(worst_gap_m, (follower - (leader - runtime::Vec2(2.0, 0.0))).norm());
    return (leader - step.goal_m).norm() < 1.0 && (follower - (leader - runtime::Vec2(2.0, 0.0))).norm() < 0.75;
  }, 180.0);
  for (auto& r : robots) r->signal(SIGTERM);
  for (auto& r : robots) CHECK(r->wait(std::chrono::seconds(10)) == 0);
  INFO("leader at " << emu->snapshot(0).pose.position_m.transpose() << ", follower at "
                    << emu->snapshot(1).pose.position_m.transpose() << "; worst gap " << worst_gap_m << " m");
  CHECK(arrived);
  // It kept its station on the way, within the formation's controlled zone.
  CHECK(worst_gap_m < 2.5);
  // What it knew of the leader came from its camera: no heading, no speed.
  CHECK(seen.perceptions_with_leader > 50);
  CHECK(seen.status_like_readings == 0);
  CHECK(emu->snapshot(1).frames > 0);
}
