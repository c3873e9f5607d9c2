// End to end with no simulator: two scripted bodies (one following a pose script,
// one moving as its controller commands), two scouts robot executables driving them
// in real time, and mlab run --robots carrying out a mission over them.
#include "child_process.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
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

TEST_CASE("scripted_body reports a bad pose script at its line and column and exits 1") {
  const std::string dir = temp_dir() + "_bad";
  std::filesystem::create_directories(dir);
  write(dir + "/bad.pose", "at 0 1 2\nat 5 x 3\n");
  ChildProcess bodies({SCRIPTED_BODY_PATH, "--id", "0", "--script", dir + "/bad.pose"}, dir + "/out.txt");
  CHECK(bodies.wait(std::chrono::seconds(10)) == 1);
  CHECK(bodies.output() == dir + "/bad.pose:2:6: error: 'x' is not a finite number\nat 5 x 3\n     ^\n");
  std::filesystem::remove_all(dir);
}
