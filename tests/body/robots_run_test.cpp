// End to end with no simulator: two scripted bodies (one following a pose script,
// one moving as its controller commands), two scouts robot executables driving them
// in real time, and mlab run --robots carrying out a mission over them.
#include "child_process.hpp"
#include "run_log_reader.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <unistd.h>

using cohort::test::ChildProcess;

namespace {

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cohort_body_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("mlab run --robots carries out a mission with scripted bodies and no simulator") {
  const std::string dir = temp_dir();
  const std::string url = "udpm://239.255.76.67:17731?ttl=0";
  write(dir + "/field.ovl",
        "scenario \"Body test\"\nMISSION-AREA 100 100\nControl Measures :\nPP Start 10 50\nPP Goal 60 50\n");
  write(dir + "/mission",
        "MISSION NAME \"Scripted bodies\"\n"
        "OVERLAY \"" + dir + "/field.ovl\"\n"
        "NEW-ROBOT scout \"mlab-2.0-robot\" \"blue\" ( formation_spacing = 5 )\n"
        "UNIT <pair> scout scout\n"
        "COMMAND LIST:\n"
        " 0. UNIT pair START PP-START 0 5\n"
        " 1. UNIT pair MOVETO PP-GOAL FORMATION Line\n"
        " 2. UNIT pair STOP\n"
        " 3. Quit\n");
  // Robot 0's pose is scripted: from beside the start to beside the goal in 12 s.
  write(dir + "/robot0.pose", "# a pose script\nat 0 10 47.5 0\nat 2 10 47.5 0\nat 14 60 47.5 0\n");
  ChildProcess bodies({SCRIPTED_BODY_PATH, "--id", "0", "--id", "1", "--script", dir + "/robot0.pose", "--start", "10",
                       "52.5", "--spacing", "5", "--lcm-url", url},
                      dir + "/bodies.txt");
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < 2; ++id)
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{SCOUTS_PATH, "--id", std::to_string(id), "--lcm-url", url, "--realtime", "--seed",
                                 std::to_string(1 + id), "--param", "formation_spacing=5"},
        dir + "/robot" + std::to_string(id) + ".txt"));
  ChildProcess console({MLAB_PATH, "run", "--robots", "--lcm-url", url, "--lost-after", "5", "--max-time", "120",
                        "--picture", dir + "/run.png", dir + "/mission"},
                       dir + "/mlab.txt");
  const int status = console.wait(std::chrono::seconds(180));
  const std::string out = console.output();
  INFO(out);
  INFO(bodies.output());
  CHECK(status == 0);
  CHECK(out.find("waiting for 2 robots") != std::string::npos);
  CHECK(out.find("completed: 4 of 4 steps") != std::string::npos);
  CHECK(out.find("2 robots, 0 lost") != std::string::npos);
  CHECK(std::filesystem::file_size(dir + "/run.png") > 1000);
  for (auto& r : robots) {
    r->signal(SIGTERM);
    CHECK(r->wait(std::chrono::seconds(10)) == 0);
  }
  bodies.signal(SIGTERM);
  CHECK(bodies.wait(std::chrono::seconds(10)) == 0);
  // The commanded body went most of the way east on its controller's commands, and
  // was left safe when its robot stopped; the scripted one kept to its script.
  const std::string summary = bodies.output();
  INFO(summary);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  unsigned long long commands0 = 0, commands1 = 0, safe0 = 0, safe1 = 0;
  const auto at0 = summary.find("scripted_body: robot 0 at");
  const auto at1 = summary.find("scripted_body: robot 1 at");
  REQUIRE(at0 != std::string::npos);
  REQUIRE(at1 != std::string::npos);
  REQUIRE(std::sscanf(summary.c_str() + at0, "scripted_body: robot 0 at (%lf, %lf), %llu commands, %llu safe stops", &x0,
                      &y0, &commands0, &safe0) == 4);
  REQUIRE(std::sscanf(summary.c_str() + at1, "scripted_body: robot 1 at (%lf, %lf), %llu commands, %llu safe stops", &x1,
                      &y1, &commands1, &safe1) == 4);
  CHECK(x0 > 30.0);  // along its script, whatever it was commanded
  CHECK(y0 == 47.5);
  CHECK(commands0 > 20);
  CHECK(commands1 > 20);
  CHECK(x1 > 35.0);
  CHECK(safe1 >= 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("mlab run --robots with an operator: TELOP hands the bodies to the joystick, param reaches the robots") {
  const std::string dir = temp_dir() + "_operator";
  std::filesystem::create_directories(dir);
  const std::string url = "udpm://239.255.76.67:17732?ttl=0";
  write(dir + "/field.ovl", "scenario \"Operator test\"\nMISSION-AREA 100 100\nControl Measures :\nPP Start 10 50\n");
  write(dir + "/mission",
        "MISSION NAME \"Driven bodies\"\n"
        "OVERLAY \"" + dir + "/field.ovl\"\n"
        "UNIT <pair> ROBOT ROBOT\n"
        "COMMAND LIST:\n"
        " 0. UNIT pair START PP-START 0 5\n"
        " 1. UNIT pair TELOP\n"
        " 2. Quit\n");
  write(dir + "/driver.op",
        "at 1 joystick 1 0 unit pair\nat 3 param navigation_teleautonomy_gain 1.5\n"
        "at 9 joystick off\nat 9 continue\n");
  ChildProcess bodies({SCRIPTED_BODY_PATH, "--id", "0", "--id", "1", "--start", "10", "47.5", "--spacing", "5",
                       "--lcm-url", url},
                      dir + "/bodies.txt");
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < 2; ++id)
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{SCOUTS_PATH, "--id", std::to_string(id), "--lcm-url", url, "--realtime", "--seed",
                                 std::to_string(1 + id)},
        dir + "/robot" + std::to_string(id) + ".txt"));
  ChildProcess console({MLAB_PATH, "run", "--robots", "--lcm-url", url, "--lost-after", "5", "--max-time", "60",
                        "--log", dir + "/run.lcmlog", "--operator", dir + "/driver.op", dir + "/mission"},
                       dir + "/mlab.txt");
  const int status = console.wait(std::chrono::seconds(120));
  const std::string out = console.output();
  INFO(out);
  CHECK(status == 0);
  CHECK(out.find("pair TELOP, until continue") != std::string::npos);
  CHECK(out.find("completed: 3 of 3 steps") != std::string::npos);
  CHECK(out.find("REFUSED") == std::string::npos);
  for (auto& r : robots) {
    r->signal(SIGTERM);
    CHECK(r->wait(std::chrono::seconds(10)) == 0);
  }
  bodies.signal(SIGTERM);
  CHECK(bodies.wait(std::chrono::seconds(10)) == 0);
  // Both bodies were driven east by the joystick, from x = 10.
  const std::string summary = bodies.output();
  INFO(summary);
  for (int id = 0; id < 2; ++id) {
    double x = 0, y = 0;
    const std::string head = "scripted_body: robot " + std::to_string(id) + " at (";
    const auto at = summary.find(head);
    REQUIRE(at != std::string::npos);
    REQUIRE(std::sscanf(summary.c_str() + at + head.size(), "%lf, %lf", &x, &y) == 2);
    CHECK(x > 20.0);
  }
  // The joystick went out on the unit's TELEOP channel (sent again while held), and the
  // robots report the gain the operator set in the statuses of the perceptions after it.
  const std::string log = dir + "/run.lcmlog";
  const auto teleops = cohort::mlab::test::read_messages<cohort::lcmt_teleautonomy>(
      log, [](const std::string& c) { return c == "COHORT/TEAM/pair/TELEOP"; });
  REQUIRE(teleops.size() >= 2);
  CHECK(teleops.front().active);
  CHECK(teleops.front().direction.x == 1.0);
  CHECK(teleops.front().magnitude == 1.0);
  CHECK_FALSE(teleops.back().active);
  std::map<int, double> last_gain;
  for (const auto& st : cohort::mlab::test::statuses(log))
    for (int i = 0; i < st.num_active_behaviors; ++i)
      if (st.active_behaviors[static_cast<std::size_t>(i)] == "teleautonomy") last_gain[st.robot_id] = st.active_gains[static_cast<std::size_t>(i)];
  REQUIRE(last_gain.size() == 2);
  for (const auto& [id, gain] : last_gain) CHECK(gain == 1.5);
  std::filesystem::remove_all(dir);
}

TEST_CASE("scripted_body reports a bad pose script at its line and column and exits 1") {
  const std::string dir = temp_dir() + "_bad";
  std::filesystem::create_directories(dir);
  write(dir + "/bad.pose", "at 0 1 2\nat 5 x 3\n");
  ChildProcess bodies({SCRIPTED_BODY_PATH, "--id", "0", "--script", dir + "/bad.pose"}, dir + "/out.txt");
  CHECK(bodies.wait(std::chrono::seconds(10)) == 1);
  CHECK(bodies.output() == dir + "/bad.pose:2:6: error: 'x' is not a finite number\nat 5 x 3\n     ^\n");
  std::filesystem::remove_all(dir);
}
