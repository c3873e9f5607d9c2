// mlab run --emulate nomad150: each robot of the mission an emulated base on a pty,
// driven by the real robot executable with its real driver, carried out as --robots.
#include "child_process.hpp"
#include "corpus.hpp"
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

namespace {

// `mission` on emulated Hummers, every robot kind `kind` the hummer_platoon robot, in
// real time: completed with `steps`, none lost, and its picture drawn.
void require_completed_on_hummers(const std::string& mission, const std::string& kind, std::size_t hummers,
                                  const std::string& steps, int port) {
  const std::string dir = temp_dir();
  const std::string name = std::filesystem::path(mission).filename().string();
  ChildProcess console({MLAB_PATH, "run", "--emulate", "hummer", "--robot", kind + "=" + HUMMER_PLATOON_PATH,
                        "--lcm-url", cohort::hw::test::own_lcm_url(port), "--max-time", "900", "--picture",
                        dir + "/" + name + ".png", mission},
                       dir + "/mlab-" + name + ".txt", "/dev/null");
  const int status = console.wait(std::chrono::seconds(1000));
  const std::string out = console.output();
  INFO(out);
  CHECK(status == 0);
  CHECK(out.find(std::to_string(hummers) + " emulated Hummers on ptys") != std::string::npos);
  CHECK(out.find("completed: " + steps + " steps") != std::string::npos);
  CHECK(out.find(std::to_string(hummers) + " robots, 0 lost") != std::string::npos);
  CHECK(std::filesystem::file_size(dir + "/" + name + ".png") > 1000);
}

}  // namespace

// The report's Demo C formations, column to wedge to line (missions/hummer_democ and
// hummer_democ2, one overlay), on three and on two emulated Hummers.
TEST_CASE("mlab run --emulate hummer drives column, wedge and line on three emulated Hummers") {
  require_completed_on_hummers(COHORT_MISSIONS_DIR "/hummer_democ", "hummer", 3, "6 of 6", 1);
}

TEST_CASE("mlab run --emulate hummer drives column, wedge and line on two emulated Hummers") {
  require_completed_on_hummers(COHORT_MISSIONS_DIR "/hummer_democ2", "hummer", 2, "6 of 6", 2);
}

// The corpus's own democ, unchanged, its two bluerobots on emulated Hummers: the
// column splits to Rec-1 and Rec-2, on to Op-1 and Op-2, and back in column (both
// Hummers turn about at once, which once left them stopped inside each other's
// clearance for good: held_clearance_m).
TEST_CASE("mlab run --emulate hummer completes the corpus democ on two emulated Hummers") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  require_completed_on_hummers((*corpus / "mlab-2.0_demos/democ").string(), "bluerobot", 2, "11 of 11", 3);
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
