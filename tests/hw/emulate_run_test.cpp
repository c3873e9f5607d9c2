// mlab run --emulate nomad150: each robot of the mission an emulated base on a pty,
// driven by the real robot executable with its real driver, carried out as --robots.
#include "child_process.hpp"
#include "own_lcm_url.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

using cohort::test::ChildProcess;

namespace {

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cohort_emulate_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("mlab run --emulate nomad150 carries out a mission on an emulated Nomad, around an obstacle") {
  const std::string dir = temp_dir();
  write(dir + "/room.ovl",
        "scenario \"Emulated\"\nMISSION-AREA 20 20\nControl Measures :\nPP Start 2 10\nPP Goal 12 10\n"
        "OBSTACLE 7 10 0.6\n");
  write(dir + "/mission",
        "MISSION NAME \"Across the room\"\n"
        "OVERLAY \"" + dir + "/room.ovl\"\n"
        "NEW-ROBOT nomad \"mlab-2.0-robot\" \"blue\" ( navigation_success_radius = 0.5, move_to_goal_success_radius = 0.5,\n"
        "  avoid_obstacle_safety_margin = 0.2, avoid_obstacle_sphere = 1.5, navigation_avoid_past_gain = 0,\n"
        "  navigation_noise_gain = 0 )\n"
        "UNIT <solo> nomad\n"
        "COMMAND LIST:\n"
        " 0. UNIT solo START PP-START 0 5\n"
        " 1. UNIT solo MOVETO PP-GOAL\n"
        " 2. Quit\n");
  ChildProcess console({MLAB_PATH, "run", "--emulate", "nomad150", "--lcm-url", cohort::hw::test::own_lcm_url(0),
                        "--max-time", "300", "--picture", dir + "/run.png", dir + "/mission"},
                       dir + "/mlab.txt");
  const int status = console.wait(std::chrono::seconds(400));
  const std::string out = console.output();
  INFO(out);
  CHECK(status == 0);
  CHECK(out.find("1 emulated Nomad 150s on ptys") != std::string::npos);
  CHECK(out.find("START places simulated robots only") == std::string::npos);
  CHECK(out.find("completed: 3 of 3 steps") != std::string::npos);
  CHECK(out.find("1 robots, 0 lost") != std::string::npos);
  CHECK(std::filesystem::file_size(dir + "/run.png") > 1000);
}

TEST_CASE("mlab run --emulate hummer carries out a column, then a wedge, on two emulated Hummers") {
  const std::string dir = temp_dir();
  write(dir + "/lot.ovl",
        "SCENARIO \"Emulated Hummers\"\nMISSION-AREA 300 200\nCONTROL MEASURES:\n"
        "AA Staging 20 20  80 20  80 80  20 80\nPP Column-End 150 50 30\nPP Wedge-End 250 50 30\n");
  write(dir + "/mission",
        "MISSION NAME \"Column and wedge\"\n"
        "OVERLAY \"" + dir + "/lot.ovl\"\n"
        "NEW-ROBOT hummer \"hummer_platoon\" ( robot_type = HUMMER, formation_spacing = 25, formation_slop = 10 )\n"
        "UNIT <hummers> hummer hummer\n"
        "COMMAND LIST:\n"
        " 0. UNIT hummers START AA-Staging 0 15\n"
        " 1. UNIT hummers MOVETO Column-End FORMATION Column\n"
        " 2. UNIT hummers MOVETO Wedge-End FORMATION Wedge\n"
        " 3. UNIT hummers STOP\n"
        " 4. QUIT\n");
  ChildProcess console({MLAB_PATH, "run", "--emulate", "hummer", "--robot", std::string("hummer=") + HUMMER_PLATOON_PATH,
                        "--lcm-url", cohort::hw::test::own_lcm_url(1), "--max-time", "300", "--picture",
                        dir + "/hummers.png", dir + "/mission"},
                       dir + "/mlab-hummer.txt", "/dev/null");
  const int status = console.wait(std::chrono::seconds(400));
  const std::string out = console.output();
  INFO(out);
  CHECK(status == 0);
  CHECK(out.find("2 emulated Hummers on ptys") != std::string::npos);
  CHECK(out.find("completed: 5 of 5 steps") != std::string::npos);
  CHECK(out.find("2 robots, 0 lost") != std::string::npos);
  CHECK(std::filesystem::file_size(dir + "/hummers.png") > 1000);
}

TEST_CASE("mlab run --emulate takes the kinds it knows, and not with --robots or --inproc") {
  const std::string dir = temp_dir();
  ChildProcess unknown({MLAB_PATH, "run", "--emulate", "denning", dir + "/mission"}, dir + "/unknown.txt");
  CHECK(unknown.wait(std::chrono::seconds(10)) == 2);
  CHECK(unknown.output().find("--emulate") != std::string::npos);
  ChildProcess both({MLAB_PATH, "run", "--emulate", "nomad150", "--robots", dir + "/mission"}, dir + "/both.txt");
  CHECK(both.wait(std::chrono::seconds(10)) == 2);
  CHECK(both.output().find("--emulate runs the robots itself, in real time: not with --robots, --inproc or --realtime") != std::string::npos);
}
