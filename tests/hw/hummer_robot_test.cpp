// The Hummer across processes: hummerctl's commands and exit codes, and the report's
// safety case: a robot executable (the hummer_platoon's, unchanged) driving an emulated
// Hummer through hummer-emulator's pty, killed with SIGKILL while the throttle is being
// applied, leaves the throttle at rest within the longest LPES pulse; and the section
// 3.2 experiments (hummer-experiment) holding the operator's headings and speeds.
#include "child_process.hpp"
#include "emulator_fixture.hpp"
#include "own_lcm_url.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/mission_step.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace cohort;
using cohort::hw::test::eventually;
using cohort::test::ChildProcess;

namespace {

std::string temp_dir(const std::string& what) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("cohort_hummer_" + what + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

struct Run {
  int status = -1;
  std::string output;
};

Run hummerctl(const std::vector<std::string>& args, const std::string& dir) {
  std::vector<std::string> argv{HUMMERCTL_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, dir + "/hummerctl.txt");
  Run r;
  r.status = p.wait(std::chrono::seconds(60));
  r.output = p.output();
  return r;
}

// The emulator's trace: the last row's throttle and speed.
struct TraceRow {
  double time_s = -1, throttle = 0, speed_mps = 0;
};
TraceRow last_row(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line.back() != ',') last = line;
  TraceRow row;
  std::vector<double> v;
  std::stringstream fields(last);
  std::string f;
  while (std::getline(fields, f, ',')) v.push_back(std::atof(f.c_str()));
  if (v.size() == 10) row = {v[0], v[8], v[5]};
  return row;
}

struct Births {
  int count = 0;
  void on(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_birth*) { ++count; }
};

}  // namespace

TEST_CASE("hummerctl moves each actuator of the emulated stack, refuses to steer standing, and exits 0, 1 or 2") {
  const std::string dir = temp_dir("ctl");
  Run r = hummerctl({"--emulate", "brake", "50%"}, dir);
  CHECK(r.status == 0);
  CHECK(r.output.find("hummerctl: brake 50.0% (encoder 2000 counts)") != std::string::npos);
  r = hummerctl({"--emulate", "throttle", "0.3", "s"}, dir);
  CHECK(r.status == 0);
  CHECK(r.output.find("hummerctl: throttle 15.0% (from the pulses; TPI 1.10 V)") != std::string::npos);
  // Standing, the steer is refused by the Steer class's rule: exit 1, said to be no device error.
  r = hummerctl({"--emulate", "steer", "20"}, dir);
  CHECK(r.status == 1);
  CHECK(r.output.find("hummerctl: refused: steer 20 deg: the wheels are not turned below 1 mph") != std::string::npos);
  CHECK(r.output.find("the vehicle goes 0.0 mph. The stack is sound") != std::string::npos);
  CHECK(r.output.find("device error") == std::string::npos);
  CHECK(r.output.find("hummerctl: steer 0.00 deg") != std::string::npos);
  r = hummerctl({"--emulate", "--seconds", "20", "speed", "5mph"}, dir);
  CHECK(r.status == 0);
  CHECK(r.output.find("hummerctl: stopped at") != std::string::npos);
  CHECK(r.output.find("hummerctl: speed 0.00 mph") != std::string::npos);
  r = hummerctl({"--emulate", "estop"}, dir);
  CHECK(r.status == 0);
  CHECK(r.output.find("hummerctl: emergency stop: throttle closed, brake on") != std::string::npos);
  CHECK(r.output.find("hummerctl: brake 50.") != std::string::npos);
  CHECK(r.output.find("hummerctl: e-stop loop closed: run (5.0 V)") != std::string::npos);
  CHECK(hummerctl({"--emulate", "estop", "now"}, dir).status == 2);
  r = hummerctl({"--emulate", "release"}, dir);
  CHECK(r.status == 0);
  r = hummerctl({"--emulate", "status"}, dir);
  CHECK(r.status == 0);
  CHECK(r.output.find("hummerctl: throttle not known (no encoder; TPI 0.50 V)") != std::string::npos);
  CHECK(hummerctl({"--emulate", "brake", "150%"}, dir).status == 2);
  CHECK(hummerctl({"--emulate", "warp"}, dir).status == 2);
  r = hummerctl({"--serial", dir + "/none", "status"}, dir);
  CHECK(r.status == 2);
  CHECK(r.output.find(dir + "/none") != std::string::npos);
}

TEST_CASE("hummerctl exits 1 on a device error, said to be one: a chip's command error") {
  const std::string dir = temp_dir("ctl-error");
  std::ofstream(dir + "/controls.txt") << "command-error 0 brake\n";
  ChildProcess emulator({HUMMER_EMULATOR_PATH, "--start", "0,0,0", "--link-dir", dir}, dir + "/emulator.txt",
                        dir + "/controls.txt");
  REQUIRE(eventually([&] { return std::filesystem::exists(dir + "/hummer0"); }));
  REQUIRE(eventually([&] { return emulator.output().find("chip: the next command an error") != std::string::npos; }));
  const Run r = hummerctl({"--serial", dir + "/hummer0", "brake", "50%"}, dir);
  CHECK(r.status == 1);
  CHECK(r.output.find("hummerctl: device error: brake: command error") != std::string::npos);
  CHECK(r.output.find("refused") == std::string::npos);
}

TEST_CASE("a robot executable killed with SIGKILL while the throttle is applied leaves it at rest within the LPES time") {
  const std::string dir = temp_dir("kill");
  ChildProcess emulator({HUMMER_EMULATOR_PATH, "--start", "0,0,0", "--link-dir", dir, "--trace", dir + "/trace.csv"},
                        dir + "/emulator.txt");
  REQUIRE(eventually([&] { return std::filesystem::exists(dir + "/hummer0"); }));
  const std::string url = cohort::hw::test::own_lcm_url(3);
  ::lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Births births;
  lcm.subscribe(std::string(lcmtypes::kBirthChannel), &Births::on, &births);
  ChildProcess robot({HUMMER_PLATOON_PATH, "--id", "0", "--lcm-url", url, "--hw",
                      "hummer:serial=" + dir + "/hummer0,x=0,y=0,heading=0"},
                     dir + "/robot.txt");
  REQUIRE(eventually([&] {
    while (lcm.handleTimeout(10) > 0) {
    }
    return births.count == 1;
  }));
  // MOVETO far east: the robot's Speed opens the throttle from a standstill.
  runtime::MissionStep step;
  step.step_index = 1;
  step.command = runtime::MissionCommand::moveto;
  step.has_goal = true;
  step.goal_m = {500.0, 0.0};
  step.success_radius_m = 5.0;
  step.unit_members.push_back(0);
  lcmt_mission_step m;
  runtime::lcm::to_message(step, m);
  m.unit_name = "solo";
  // Until the throttle is seen opening, between two rows of the trace.
  TraceRow before, now;
  const bool opening = eventually([&] {
    lcm.publish(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::mission), &m);
    before = last_row(dir + "/trace.csv");
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    now = last_row(dir + "/trace.csv");
    return now.time_s > before.time_s && now.throttle > before.throttle;
  }, 30.0);
  INFO("robot said:\n" << robot.output() << "\nemulator said:\n" << emulator.output());
  REQUIRE(opening);
  robot.signal(SIGKILL);
  robot.wait(std::chrono::seconds(5));
  const TraceRow killed = last_row(dir + "/trace.csv");
  // The longest pulse the Speed class gives is 0.25 s; the trace's rows are 0.1 s apart.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const TraceRow rest = last_row(dir + "/trace.csv");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const TraceRow later = last_row(dir + "/trace.csv");
  CAPTURE(killed.throttle, rest.throttle, later.throttle);
  CHECK(later.time_s > rest.time_s + 1.0);
  CHECK(later.throttle == rest.throttle);  // at rest
  CHECK(rest.throttle - killed.throttle <= (0.25 + 0.1) / 2.0);  // at most one pulse's travel
  CHECK(rest.throttle < 1.0);  // not left applied to the stop
  emulator.signal(SIGTERM);
  CHECK(emulator.wait(std::chrono::seconds(10)) == 0);
}

TEST_CASE("the section 3.2 experiments: the emulated Hummer holds each compass heading and speed the operator gives") {
  const std::string dir = temp_dir("experiment");
  for (const char* script : {"hummer_turns.op", "hummer_hills.op"}) {
    CAPTURE(script);
    ChildProcess p({HUMMER_EXPERIMENT_PATH, std::string(OPERATORS_DIR) + "/" + script, "--csv", dir + "/run.csv",
                    "--png", dir + "/run.png"},
                   dir + "/experiment.txt");
    REQUIRE(p.wait(std::chrono::seconds(60)) == 0);
    CHECK(std::filesystem::file_size(dir + "/run.png") > 1000);
    // Every sample 15 s or more after the operator's last change: within 3 degrees and 1 mph.
    std::ifstream in(dir + "/run.csv");
    std::string line;
    std::getline(in, line);
    double changed_s = 0, last_heading = -1, last_mph = -1;
    int held = 0;
    while (std::getline(in, line)) {
      std::vector<double> v;
      std::stringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) v.push_back(std::atof(f.c_str()));
      REQUIRE(v.size() == 6);
      if (v[1] != last_heading || v[3] != last_mph) changed_s = v[0];
      last_heading = v[1];
      last_mph = v[3];
      if (v[0] - changed_s < 15.0) continue;
      ++held;
      CAPTURE(v[0]);
      CHECK(std::fabs(std::remainder(v[2] - v[1], 360.0)) < 3.0);
      CHECK(std::fabs(v[4] - v[3]) < 1.0);
    }
    CHECK(held > 600);
  }
}
