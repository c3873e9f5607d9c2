// End-to-end runs with real processes: simserver and formation_robot executables
// over LCM multicast on loopback (ttl=0, so nothing leaves the machine), and the same
// run in-process. The mission is the first leg of Cohort's demo mission
// (missions/dogleg): the team starts at AA-Staging (START AA-Staging 0 20) and moves
// 800 m east to PP-Bend across a random field (2 % coverage, radii 3..15 m, seed
// 5052), in wedge formation.

#include "child_process.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"

#include "cohort/lcmt_sim_clock.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

using cohort::test::ChildProcess;
using cohort::test::value_after;

namespace {

const std::string kOverlay = std::string(COHORT_MISSIONS_DIR) + "/dogleg.ovl";
constexpr int kSeed = 11;

std::vector<std::string> server_args(const std::vector<std::string>& extra) {
  std::vector<std::string> args{SIMSERVER_PATH, kOverlay, "--start", "AA-Staging", "--start-offset", "0,20", "--goal",
                                "PP-Bend", "--formation", "wedge", "--obstacle-coverage", "2", "--min-obstacle-radius",
                                "3", "--max-obstacle-radius", "15", "--obstacle-seed", "5052", "--seed",
                                std::to_string(kSeed), "--max-time", "400", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::string log_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_it_" + name + "_" + std::to_string(getpid()) + ".log"))
      .string();
}

// Each test its own multicast port, so tests running side by side do not mix.
std::string lcm_url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

std::vector<std::unique_ptr<ChildProcess>> start_robots(const std::string& url, int n, const std::string& tag) {
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < n; ++id)
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{FORMATION_ROBOT_PATH, "--id", std::to_string(id), "--lcm-url", url, "--seed",
                                 std::to_string(kSeed + id)},
        log_path(tag + "_robot" + std::to_string(id))));
  return robots;
}

struct RunResult {
  int status = -1;
  std::string output;
};

RunResult run_in_process() {
  ChildProcess server(server_args({"--inproc"}), log_path("inproc"));
  RunResult r;
  r.status = server.wait(std::chrono::seconds(300));
  r.output = server.output();
  return r;
}

// Follows the simulator's clock until it reaches `t_s` (false after a minute without).
bool wait_for_sim_time(lcm::LCM& bus, double t_s) {
  struct Watch {
    double time_s = -1;
    void on(const lcm::ReceiveBuffer*, const std::string&, const cohort::lcmt_sim_clock* m) { time_s = m->sim_time_s; }
  } watch;
  auto* sub = bus.subscribe(std::string(cohort::lcmtypes::kSimClockChannel), &Watch::on, &watch);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (watch.time_s < t_s && std::chrono::steady_clock::now() < deadline) bus.handleTimeout(100);
  bus.unsubscribe(sub);
  return watch.time_s >= t_s;
}

}  // namespace

TEST_CASE("in-process: four formation robots cross the demo mission's obstacle field in wedge") {
  const RunResult r = run_in_process();
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("4 of 4 robots alive, 4 arrived") != std::string::npos);
  CHECK(value_after(r.output, "robot-obstacle") == "0");
  CHECK(value_after(r.output, "robot-robot") == "0");
  // The robots keep station within the controlled zone of maintain-formation (dead
  // zone 5 m + saturation 20 m = 25 m), where its pull is below full strength: on
  // average a robot is well inside it, while avoiding obstacles and each other.
  const double mean_error = std::stod(value_after(r.output, "formation error mean"));
  CHECK(mean_error < 25.0);
  // The same seed twice: the same trajectory, bit for bit.
  const RunResult again = run_in_process();
  CHECK(value_after(again.output, "trajectory hash") == value_after(r.output, "trajectory hash"));
}

TEST_CASE("a different obstacle seed gives a different obstacle field and trajectory") {
  ChildProcess a(server_args({"--inproc", "--max-time", "1"}), log_path("seed_a"));
  ChildProcess b(server_args({"--inproc", "--max-time", "1", "--obstacle-seed", "450"}), log_path("seed_b"));
  a.wait(std::chrono::seconds(120));
  b.wait(std::chrono::seconds(120));
  const std::string ha = value_after(a.output(), "trajectory hash"), hb = value_after(b.output(), "trajectory hash");
  INFO(a.output() << b.output());
  REQUIRE_FALSE(ha.empty());
  CHECK(ha != hb);  // the field is part of the trajectory hash from tick 0
}

TEST_CASE("four robot processes in lockstep over LCM give the in-process run's trajectory") {
  const std::string url = lcm_url(17671);
  ChildProcess server(server_args({"--lcm-url", url, "--wait-births", "30"}), log_path("lcm_server"));
  // Listening before the robots start: the run cannot begin without them.
  lcm::LCM bus(url);
  auto robots = start_robots(url, 4, "lcm");
  // Malformed traffic on the robots' channels (robot 2's link port) is counted and
  // dropped, never a crash.
  {
    std::string link;
    REQUIRE(cohort::lcmtypes::robot_link_url(url, 2, &link));
    lcm::LCM link_bus(link);
    REQUIRE(wait_for_sim_time(bus, 1.0));
    const std::vector<std::uint8_t> junk{0xde, 0xad, 0xbe, 0xef, 1, 2, 3};
    // Back to back, early in a run that lasts under a second of wall time.
    for (int i = 0; i < 5; ++i)
      link_bus.publish(cohort::lcmtypes::robot_channel(2, cohort::lcmtypes::RobotChannel::command), junk.data(),
                       static_cast<unsigned>(junk.size()));
  }
  const int status = server.wait(std::chrono::seconds(400));
  const std::string out = server.output();
  INFO(out);
  REQUIRE(status == 0);
  CHECK(out.find("4 of 4 robots alive, 4 arrived") != std::string::npos);
  CHECK(value_after(out, "robot-obstacle") == "0");
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex(R"((\d+) malformed)")));
  // The junk was counted and dropped (>= 1: a datagram may be lost on a loaded
  // machine; the exact counting is unit-tested in the server and robot host tests).
  CHECK(std::stoi(m[1]) >= 1);
  for (auto& r : robots) CHECK(r->wait(std::chrono::seconds(20)) == 0);  // they quit when told
  const RunResult in_process = run_in_process();
  CHECK(value_after(out, "trajectory hash") == value_after(in_process.output, "trajectory hash"));
}

TEST_CASE("killing one robot process mid-run: the simulator marks it lost and the others finish") {
  const std::string url = lcm_url(17672);
  ChildProcess server(server_args({"--lcm-url", url, "--command-timeout", "1.0"}), log_path("kill_server"));
  lcm::LCM bus(url);  // listening before the robots start: the run cannot begin without them
  auto robots = start_robots(url, 4, "kill");
  REQUIRE(wait_for_sim_time(bus, 30.0));  // well into the run
  robots[1]->signal(SIGKILL);
  const int status = server.wait(std::chrono::seconds(400));
  const std::string out = server.output();
  INFO(out);
  REQUIRE(status == 0);
  CHECK(out.find("robot 1 lost") != std::string::npos);
  CHECK(out.find("3 of 4 robots alive, 3 arrived") != std::string::npos);
}

TEST_CASE("simserver --check exits 0 for a valid overlay, 1 for errors, 2 for I/O and usage") {
  ChildProcess ok({SIMSERVER_PATH, "--check", kOverlay}, log_path("check_ok"));
  CHECK(ok.wait(std::chrono::seconds(30)) == 0);
  CHECK(ok.output().find("Staging") != std::string::npos);
  const std::string bad = log_path("bad_overlay") + ".ovl";
  {
    std::ofstream out(bad);
    out << "CONTROL MEASURES:\nPP Charlie 50\nFROB 1 2\n";
  }
  ChildProcess errors({SIMSERVER_PATH, "--check", bad}, log_path("check_bad"));
  CHECK(errors.wait(std::chrono::seconds(30)) == 1);
  CHECK(errors.output().find(bad + ":3:1: error: unknown statement 'FROB'") != std::string::npos);
  ChildProcess missing({SIMSERVER_PATH, "--check", "/nonexistent/world.ovl"}, log_path("check_missing"));
  CHECK(missing.wait(std::chrono::seconds(30)) == 2);
  ChildProcess usage({SIMSERVER_PATH, "--frobnicate"}, log_path("usage"));
  CHECK(usage.wait(std::chrono::seconds(30)) == 2);
  ChildProcess no_point(server_args({"--inproc", "--goal", "PP-Nowhere"}), log_path("no_point"));
  CHECK(no_point.wait(std::chrono::seconds(30)) == 2);
  CHECK(no_point.output().find("no point 'PP-Nowhere'") != std::string::npos);
}

TEST_CASE("the formation robot drives synchro-drive and Ackermann vehicles to the goal through simserver") {
  // Nomad 150 synchro drive at 0.6 m/s: 800 m takes about 22 minutes of simulated time.
  ChildProcess synchro({SIMSERVER_PATH, kOverlay, "--inproc", "--start", "AA-Staging", "--goal", "PP-Bend",
                        "--formation", "none", "--robots", "2", "--vehicle", "synchro", "--max-time", "3000"},
                       log_path("synchro"));
  // Hummers (Ackermann) in wedge across the obstacle field.
  ChildProcess ackermann({SIMSERVER_PATH, kOverlay, "--inproc", "--start", "AA-Staging", "--goal", "PP-Bend",
                          "--formation", "wedge", "--robots", "4", "--vehicle", "ackermann", "--obstacle-coverage",
                          "2", "--obstacle-seed", "5052", "--max-time", "1200"},
                         log_path("ackermann"));
  CHECK(synchro.wait(std::chrono::seconds(120)) == 0);
  CHECK(ackermann.wait(std::chrono::seconds(120)) == 0);
  INFO(synchro.output() << ackermann.output());
  CHECK(synchro.output().find("2 of 2 robots alive, 2 arrived") != std::string::npos);
  CHECK(ackermann.output().find("4 of 4 robots alive, 4 arrived") != std::string::npos);
  CHECK(value_after(synchro.output(), "robot-obstacle") == "0");
  CHECK(value_after(ackermann.output(), "robot-obstacle") == "0");
  CHECK(value_after(ackermann.output(), "robot-robot") == "0");
}

TEST_CASE("real-time mode ticks on the wall clock and drives robot processes that run at their own rate") {
  const std::string url = lcm_url(17673);
  // 20 simulated seconds at 20x: about one wall second, 200 ticks.
  ChildProcess server(server_args({"--lcm-url", url, "--realtime", "--speed-factor", "20", "--max-time", "20"}),
                      log_path("realtime_server"));
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < 4; ++id)
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{FORMATION_ROBOT_PATH, "--id", std::to_string(id), "--lcm-url", url, "--realtime",
                                 "--rate", "200", "--seed", std::to_string(kSeed + id)},
        log_path("realtime_robot" + std::to_string(id))));
  const int status = server.wait(std::chrono::seconds(120));
  const std::string out = server.output();
  INFO(out);
  CHECK(status == 1);  // 20 s is not enough to reach PP-Bend: the run ends at --max-time
  CHECK(out.find("(200 ticks)") != std::string::npos);
  CHECK(out.find("4 of 4 robots alive") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex(R"((\d+) commands)")));
  CHECK(std::stoi(m[1]) > 0);
  CHECK(value_after(out, "robot-obstacle") == "0");
  for (auto& r : robots) CHECK(r->wait(std::chrono::seconds(20)) == 0);
}

TEST_CASE("simserver --fault: robots arrive under latency with jitter, a skewed clock and loss, kill is mlab's") {
  const std::string url = lcm_url(17679);
  ChildProcess server(server_args({"--lcm-url", url, "--robots", "3", "--resend-after", "0.005", "--fault",
                                   "latency=0.3,jitter=0.2", "--fault", "clock-skew=1:3600.5", "--fault", "loss=0.05"}),
                      log_path("faults_server"));
  auto robots = start_robots(url, 3, "faults");
  const int status = server.wait(std::chrono::seconds(300));
  const std::string out = server.output();
  INFO(out);
  CHECK(status == 0);
  CHECK(out.find("3 of 3 robots alive, 3 arrived") != std::string::npos);
  CHECK(out.find("simserver: faults: ") != std::string::npos);
  CHECK(value_after(out, "simserver: faults:") != "0");  // perceptions and commands dropped
  for (auto& r : robots) r->wait(std::chrono::seconds(20));

  ChildProcess kill(server_args({"--fault", "kill=0@10"}), log_path("faults_kill"));
  CHECK(kill.wait(std::chrono::seconds(30)) == 2);
  CHECK(kill.output().find("simserver: --fault kill and freeze signal the robots' processes, which mlab starts") !=
        std::string::npos);
  ChildProcess unknown(server_args({"--fault", "partition=7@1..2"}), log_path("faults_unknown"));
  CHECK(unknown.wait(std::chrono::seconds(30)) == 2);
  CHECK(unknown.output().find("simserver: --fault 'partition=7@1..2': no robot '7' in the run") != std::string::npos);
  ChildProcess inproc(server_args({"--inproc", "--fault", "loss=0.1"}), log_path("faults_inproc"));
  CHECK(inproc.wait(std::chrono::seconds(30)) == 2);
}
