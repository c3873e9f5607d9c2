// The scouts robot answers to the parameter keys the original MissionLab robot
// (mlab-2.0-robot) answered to, as the corpus's CMDL NEW-ROBOT lines pass them: the
// generated controller in process, and the built `scouts` executable, started with
// them as `--param` (what mlab does), coming up and quitting when told.

#include "child_process.hpp"
#include "scouts.hpp"

#include "cohort/lcmtypes/channels.hpp"

#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_sim_control.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

using cohort::test::ChildProcess;
using Scout = cohort::generated::scout::Scout;

namespace {

// Every behaviour key the corpus's NEW-ROBOT lines pass (mlab-2.0_demos: drv,
// robot-lab1, peaceful, robot-lab2), with drv's and robot-lab1's values. (They also
// pass robot_type, tty_num and run_type: the robot's type and serial port, not
// behaviour parameters; the console maps them.)
const std::vector<std::pair<std::string, double>> kCorpusKeys{
    {"avoid_obstacle_sphere", 1.25},
    {"navigation_success_radius", 0.3},
    {"move_to_goal_success_radius", 0.3},
    {"navigation_noise_gain", 0},
    {"navigation_move_to_goal_gain", 1.0},
    {"navigation_avoid_obstacle_gain", 0.7},
    {"navigation_avoid_robot_gain", 0},
    {"navigation_formation_gain", 0},
    {"base_velocity", 0.05},
    {"max_velocity", 0.05},
};

// The original robot's other keys (missionlab-notes.md) that the scouts robot has.
const std::vector<std::string> kOtherOriginalKeys{
    "detect_obs_range",          "avoid_obstacle_safety_margin", "occupy_move_to_goal_gain",
    "occupy_avoid_obstacle_gain", "formation_spacing",           "formation_saturation_length",
    "formation_dead_zone_radius", "formation_slop",              "navigation_avoid_robot_sphere",
    "navigation_avoid_robot_min_range", "occupy_avoid_robot_sphere", "occupy_avoid_robot_min_range",
};

std::string log_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_scouts_" + name + "_" + std::to_string(getpid()) + ".log"))
      .string();
}

}  // namespace

TEST_CASE("the scouts controller takes every key the corpus's NEW-ROBOT lines pass, and the original's others") {
  std::string error;
  auto scout = Scout::create(1, &error);
  INFO(error);
  REQUIRE(scout);
  for (const auto& [key, value] : kCorpusKeys) {
    INFO(key);
    CHECK(scout->parameters().set(key, value, &error));
    CHECK(scout->parameters().get(key) == value);
  }
  for (const auto& key : kOtherOriginalKeys) {
    INFO(key);
    CHECK(scout->parameters().get(key).has_value());
  }
}

TEST_CASE("navigation_success_radius is a second name for move_to_goal_success_radius") {
  std::string error;
  auto scout = Scout::create(1, &error);
  REQUIRE(scout);
  CHECK(scout->parameters().get("navigation_success_radius") == 5.0);  // Balch's radius
  REQUIRE(scout->parameters().set("navigation_success_radius", 0.3, &error));
  CHECK(scout->parameters().get("move_to_goal_success_radius") == 0.3);
  REQUIRE(scout->parameters().set("move_to_goal_success_radius", 2.0, &error));
  CHECK(scout->parameters().get("navigation_success_radius") == 2.0);
}

TEST_CASE("the scouts executable starts with the corpus's NEW-ROBOT keys as --param, and quits when told") {
  const std::string url = "udpm://239.255.76.67:17695?ttl=0";
  ::lcm::LCM bus(url);
  REQUIRE(bus.good());
  struct Watch {
    std::vector<cohort::lcmt_robot_birth> births;
    std::vector<cohort::lcmt_robot_death> deaths;
    void on_birth(const ::lcm::ReceiveBuffer*, const std::string&, const cohort::lcmt_robot_birth* m) {
      births.push_back(*m);
    }
    void on_death(const ::lcm::ReceiveBuffer*, const std::string&, const cohort::lcmt_robot_death* m) {
      deaths.push_back(*m);
    }
  } watch;
  bus.subscribe(std::string(cohort::lcmtypes::kBirthChannel), &Watch::on_birth, &watch);
  bus.subscribe(std::string(cohort::lcmtypes::kDeathChannel), &Watch::on_death, &watch);

  std::vector<std::string> args{SCOUTS_PATH, "--id", "6", "--lcm-url", url, "--name", "stimpy-the-robot"};
  for (const auto& [key, value] : kCorpusKeys) {
    args.push_back("--param");
    args.push_back(key + "=" + std::to_string(value));
  }
  ChildProcess robot(args, log_path("keys"));
  REQUIRE(robot.pid() > 0);
  // Its birth comes after every --param was applied (a refused one exits 2 first).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (watch.births.empty() && std::chrono::steady_clock::now() < deadline) bus.handleTimeout(100);
  INFO(robot.output());
  REQUIRE(watch.births.size() == 1);
  CHECK(watch.births[0].robot_id == 6);
  CHECK(watch.births[0].name == "stimpy-the-robot");
  cohort::lcmt_sim_control quit{};
  quit.op = cohort::lcmt_sim_control::OP_QUIT;
  bus.publish(std::string(cohort::lcmtypes::kSimControlChannel), &quit);
  CHECK(robot.wait(std::chrono::seconds(30)) == 0);
  while (bus.handleTimeout(100) > 0) {
  }
  REQUIRE(watch.deaths.size() == 1);
  CHECK(watch.deaths[0].reason == "quit");
}

TEST_CASE("the scouts executable refuses a key it does not have, naming it, with exit status 2") {
  ChildProcess robot({SCOUTS_PATH, "--id", "0", "--lcm-url", "memq://", "--param", "navigation_success_radius=0.3",
                      "--param", "no_such_key=1"},
                     log_path("refused"));
  CHECK(robot.wait(std::chrono::seconds(30)) == 2);
  CHECK(robot.output().find("--param no_such_key") != std::string::npos);
}
