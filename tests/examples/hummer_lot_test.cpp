// The Hummer lot (missions/hummer_lot, the report's section 3.2): three Hummers of
// examples/hummer_platoon (ugv architecture, Ackermann vehicles in the simulator) are
// driven by the operator by compass heading and speed (missions/operators/hummer_lot.op)
// through the lot, and complete the mission to the gate on their own. Their positions
// in the run's log say they went the way, and about as fast, as they were told.

#include "child_process.hpp"
#include "run_log_reader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using cohort::test::ChildProcess;
using namespace cohort::mlab::test;

namespace {

constexpr double kMph = 0.44704;

// The team's mean velocity (east, north), m/s, between two mission times.
std::pair<double, double> mean_velocity(const std::string& log, double from_s, double to_s) {
  const auto a = mean_position(state_at(log, from_s), {0, 1, 2});
  const auto b = mean_position(state_at(log, to_s), {0, 1, 2});
  return {(b.first - a.first) / (to_s - from_s), (b.second - a.second) / (to_s - from_s)};
}

}  // namespace

TEST_CASE("Hummers driven by compass heading and speed go that way at that speed, and complete the mission") {
  const std::string log =
      (std::filesystem::temp_directory_path() / ("cohort_hummer_lot_" + std::to_string(getpid()) + ".lcmlog")).string();
  const std::string missions = COHORT_MISSIONS_DIR;
  ChildProcess p({MLAB_PATH, "run", "--robot", std::string("hummer=") + HUMMER_PLATOON_PATH, "--lcm-url",
                  "udpm://239.255.76.67:7745?ttl=0", "--log", log, "--operator", missions + "/operators/hummer_lot.op",
                  missions + "/hummer_lot"},
                 log + ".txt");
  const int status = p.wait(std::chrono::seconds(300));
  INFO(p.output());
  REQUIRE(status == 0);
  CHECK(p.output().find("hummers TELOP, until continue") != std::string::npos);
  CHECK(p.output().find("joystick heading 0 speed 8") != std::string::npos);
  CHECK(p.output().find("completed: 5 of 5 steps") != std::string::npos);
  CHECK(p.output().find("collisions robot-obstacle 0, robot-robot 0") != std::string::npos);
  // Heading 0 (north) at 8 mph from t=20 s: once turned, north at about 8 mph.
  const auto north = mean_velocity(log, 35, 55);
  CHECK(north.second == Approx(8 * kMph).epsilon(0.15));
  CHECK(std::abs(north.first) < 0.5);
  // Heading 90 (east) at 8 mph from t=60 s, then 4 mph from t=120 s.
  const auto east = mean_velocity(log, 80, 115);
  CHECK(east.first == Approx(8 * kMph).epsilon(0.15));
  CHECK(std::abs(east.second) < 0.5);
  const auto slow = mean_velocity(log, 130, 140);
  CHECK(slow.first == Approx(4 * kMph).epsilon(0.2));
}
