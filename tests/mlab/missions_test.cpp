// Missions run with the mlab executable, as a user runs them: in process and with
// robot processes over LCM multicast on loopback (each test its own port), and with
// robots started on their own before mlab (--robots). Cohort's own mission
// (missions/dogleg) runs on a bare clone; the corpus missions when the corpus is there.

#include "child_process.hpp"
#include "corpus.hpp"
#include "run_log_reader.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_fault_event.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"

#include <lcm/lcm-cpp.hpp>

#include <catch2/catch.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

using cohort::test::ChildProcess;
using cohort::test::value_after;

namespace {

const std::string kMissions = std::string(COHORT_MISSIONS_DIR) + "/";
const std::string kDogleg = kMissions + "dogleg";

// The corpus's mlab-2.0_demos folder, ending in '/', or a skip (common/corpus.hpp).
std::optional<std::string> corpus_demos() {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return std::nullopt;
  return (*corpus / "mlab-2.0_demos").string() + "/";
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_mlab_" + name + "_" + std::to_string(getpid()))).string();
}

std::string lcm_url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

struct Run {
  int status = -1;
  std::string output;
};

Run mlab(const std::vector<std::string>& args, const std::string& tag, int timeout_s = 600) {
  std::vector<std::string> argv{MLAB_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, temp_path(tag + ".txt"));
  Run r;
  r.status = p.wait(std::chrono::seconds(timeout_s));
  r.output = p.output();
  return r;
}

// "7 of 7" from "mlab: mission "..." completed: 7 of 7 steps in ...".
std::string steps_of(const std::string& output) {
  const auto at = output.find(" steps in ");
  if (at == std::string::npos) return "";
  const auto colon = output.rfind(": ", at);
  return output.substr(colon + 2, at - colon - 2);
}

std::string hash_of(const std::string& output) { return value_after(output, "trajectory hash"); }

// The mission time of the summary's "... steps in 449.3 s simulated".
double mission_seconds(const std::string& output) {
  const auto at = output.find(" s simulated");
  if (at == std::string::npos) return -1.0;
  const auto from = output.rfind(" in ", at);
  return std::stod(output.substr(from + 4, at - from - 4));
}

void require_completed(const Run& r, const std::string& steps) {
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("completed:") != std::string::npos);
  CHECK(steps_of(r.output) == steps);
}

}  // namespace

// Cohort's own mission: what scripts/demo runs, on any clone.
TEST_CASE("dogleg, the demo mission, runs to completion in process with no collision") {
  const Run r = mlab({"run", "--inproc", kDogleg}, "dogleg");
  require_completed(r, "6 of 6");
  CHECK(r.output.find("scouts MOVETO PP-Bend (wedge)") != std::string::npos);
  CHECK(r.output.find("scouts MOVETO PP-Saddle (column)") != std::string::npos);
  CHECK(r.output.find("scouts MOVETO OBJ-Summit (line)") != std::string::npos);
  CHECK(r.output.find("4 robots, 0 lost; collisions robot-obstacle 0, robot-robot 0") != std::string::npos);
}

TEST_CASE("dogleg with robot processes in lockstep gives the in-process run's trajectory") {
  const Run inproc = mlab({"run", "--inproc", "--quiet", kDogleg}, "dogleg_inproc");
  const Run procs = mlab({"run", "--quiet", "--lcm-url", lcm_url(17715), kDogleg}, "dogleg_procs");
  require_completed(procs, "6 of 6");
  CHECK_FALSE(hash_of(procs.output).empty());
  CHECK(hash_of(procs.output) == hash_of(inproc.output));
}

// Two runs started at once with no --lcm-url, each with its own robot processes: each
// is on an LCM of its own, so neither hears the other's robots, and both give the
// in-process trajectory (on one LCM they answered each other's server).
TEST_CASE("two runs with robot processes at once, no --lcm-url given, do not hear each other") {
  const Run inproc = mlab({"run", "--inproc", "--quiet", kDogleg}, "dogleg_alone");
  std::vector<std::string> argv{MLAB_PATH, "run", kDogleg};
  ChildProcess first(argv, temp_path("twin_first.txt"));
  ChildProcess second(argv, temp_path("twin_second.txt"));
  const int first_status = first.wait(std::chrono::seconds(600));
  const int second_status = second.wait(std::chrono::seconds(600));
  for (const auto* p : {&first, &second}) {
    const std::string out = p->output();
    INFO(out);
    CHECK(out.find("mlab: the robots are on LCM udpm://239.255.76.67:") != std::string::npos);
    CHECK(steps_of(out) == "6 of 6");
    CHECK(hash_of(out) == hash_of(inproc.output));
  }
  CHECK(first_status == 0);
  CHECK(second_status == 0);
  CHECK(value_after(first.output(), "the robots are on LCM") != value_after(second.output(), "the robots are on LCM"));
}

// Every corpus mission the issue names, in process, to completion (seed 1).
TEST_CASE("example_turn runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "example_turn"}, "turn"), "7 of 7");
}
TEST_CASE("example_formation runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "example_formation"}, "formation"), "13 of 13");
}
TEST_CASE("example_multi runs to completion with its robot mapped") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", "--robot", "desotorobot=ROBOT", *demos + "example_multi"},
                         "multi"),
                    "13 of 13");
}
TEST_CASE("example3 runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "example3"}, "example3"), "11 of 11");
}
TEST_CASE("democ runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "democ"}, "democ"), "11 of 11");
}
TEST_CASE("democ-photo runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "democ-photo"}, "democ_photo"), "11 of 11");
}
TEST_CASE("robot-lab1 runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "robot-lab1"}, "lab1"), "7 of 7");
}
TEST_CASE("robot-lab2 runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "robot-lab2"}, "lab2"), "11 of 11");
}
TEST_CASE("peaceful runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "peaceful"}, "peaceful"), "11 of 11");
}
TEST_CASE("drv runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "drv"}, "drv"), "7 of 7");
}
TEST_CASE("tech-demo2 runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "tech-demo2"}, "td2"), "13 of 13");
}
TEST_CASE("tech-demo3 runs to completion") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "tech-demo3"}, "td3"), "13 of 13");
}

// The teleautonomy cases (box canyon, a gap too narrow, a wall across the way): what
// happens without an operator. The scouts' avoid-past schema takes them out and around;
// the original's robot (avoid-past off) stays at the obstacle until the step times out.
void require_stuck(const Run& r, const std::string& steps) {
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(r.output.find("NOT completed:") != std::string::npos);
  CHECK(steps_of(r.output) == steps);
  CHECK(r.output.find("timed out") != std::string::npos);
  CHECK(r.output.find("collisions robot-obstacle 0, robot-robot 0") != std::string::npos);
}

const std::string kNoAvoidPast = "navigation_avoid_past_gain=0";

TEST_CASE("box: the scouts leave the box canyon by avoid-past, without it they stay in it") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "box"}, "box"), "6 of 6");
  require_stuck(mlab({"run", "--inproc", "--param", kNoAvoidPast, *demos + "box"}, "box_stuck"), "2 of 6");
}
TEST_CASE("squeeze: the scouts go around the canyon with the gap, without avoid-past they stay in it") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "squeeze"}, "squeeze"), "6 of 6");
  require_stuck(mlab({"run", "--inproc", "--param", kNoAvoidPast, *demos + "squeeze"}, "squeeze_stuck"), "2 of 6");
}
TEST_CASE("tech-demo4: the scouts get around the wall by avoid-past, without it they stay at it") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--inproc", "--quiet", *demos + "tech-demo4"}, "td4"), "14 of 14");
  require_stuck(mlab({"run", "--inproc", "--param", kNoAvoidPast, *demos + "tech-demo4"}, "td4_stuck"), "9 of 14");
}
TEST_CASE("tech-demo2 without avoid-past stays in the box canyon before BP-Telop-end") {
  const auto demos = corpus_demos();
  if (!demos) return;
  const Run r = mlab({"run", "--inproc", "--param", kNoAvoidPast, *demos + "tech-demo2"}, "td2_stuck");
  require_stuck(r, "8 of 13");
  CHECK(r.output.find("step 8    FAILED") != std::string::npos);
}

TEST_CASE("mlab run refuses a --param key no robot has, naming it") {
  const Run r = mlab({"run", "--inproc", "--param", "nonsense_gain=1", kDogleg}, "param_bad", 60);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("nonsense_gain: unknown parameter nonsense_gain") != std::string::npos);
  const Run u = mlab({"run", "--inproc", "--param", "navigation_noise_gain", kDogleg}, "param_use", 60);
  CHECK(u.status == 2);
  CHECK(u.output.find("--param needs KEY=NUMBER") != std::string::npos);
}

TEST_CASE("robot processes that refuse to start leave the mission NOT completed, never vacuously done") {
  const Run r = mlab({"run", "--lcm-url", lcm_url(17714), "--wait-births", "5", "--param", "nonsense_gain=1",
                      kDogleg},
                     "procs_refuse", 120);
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(r.output.find("unknown parameter nonsense_gain") != std::string::npos);
  CHECK(r.output.find("never announced itself") != std::string::npos);
  CHECK(r.output.find("skipped: a unit of the step has no robot left") != std::string::npos);
  CHECK(r.output.find("NOT completed: 3 of 6") != std::string::npos);  // STOP, QUIT and START need no robot
  CHECK(r.output.find("4 robots, 4 lost") != std::string::npos);
}

TEST_CASE("example_multi without a mapping names the robot that does not exist here and how to map it") {
  const auto demos = corpus_demos();
  if (!demos) return;
  const Run r = mlab({"run", "--inproc", *demos + "example_multi"}, "multi_unmapped", 60);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("NEW-ROBOT desotorobot runs \"~robot/mission.linux/src/robot/robot\", which does not exist "
                      "here; map it with --robot desotorobot=EXECUTABLE") != std::string::npos);
}

TEST_CASE("example_formation with robot processes in lockstep gives the in-process run's trajectory") {
  const auto demos = corpus_demos();
  if (!demos) return;
  const Run inproc = mlab({"run", "--inproc", "--quiet", *demos + "example_formation"}, "formation_inproc");
  const Run procs =
      mlab({"run", "--quiet", "--lcm-url", lcm_url(17711), *demos + "example_formation"}, "formation_procs");
  require_completed(procs, "13 of 13");
  CHECK(hash_of(procs.output) == hash_of(inproc.output));
  CHECK_FALSE(hash_of(procs.output).empty());
}

TEST_CASE("example_multi runs with its robot mapped to robot processes") {
  const auto demos = corpus_demos();
  if (!demos) return;
  require_completed(mlab({"run", "--quiet", "--lcm-url", lcm_url(17712), "--robot", "desotorobot=ROBOT",
                          *demos + "example_multi"},
                         "multi_procs"),
                    "13 of 13");
}

TEST_CASE("a run's log replays into a picture, with its progress lines") {
  const std::string log = temp_path("dogleg.lcmlog"), png = temp_path("dogleg_replay.png");
  const Run r = mlab({"run", "--inproc", "--log", log, kDogleg}, "dogleg_log");
  require_completed(r, "6 of 6");
  const Run replay = mlab({"replay", log, "--picture", png}, "dogleg_replay", 60);
  INFO(replay.output);
  CHECK(replay.status == 0);
  CHECK(replay.output.find("mission completed") != std::string::npos);
  CHECK(replay.output.find("step 4    done") != std::string::npos);
  CHECK(std::filesystem::file_size(png) > 10000);
  std::filesystem::remove(log);
  std::filesystem::remove(png);
}

TEST_CASE("mlab run --robots commands robots started on their own, and reports one that goes silent") {
  // The robots' world: a simserver of its own, in real time (20x), its three robots at
  // AA-Staging waiting there; then three scouts processes; then mlab.
  const std::string url = lcm_url(17713);
  const std::string dir = temp_path("robots_dir");
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/pair";
  {
    std::ofstream out(script);
    out << "MISSION NAME \"Robots out there\"\n"
        << "OVERLAY \"" << kMissions << "dogleg.ovl\"\n"
        << "UNIT <pair> ROBOT ROBOT ROBOT\n"
        << "COMMAND LIST:\n"
        << " 0. UNIT pair START AA-Staging 0 20\n"
        << " 1. UNIT pair MOVETO PP-Bend FORMATION Line\n"
        << " 2. UNIT pair STOP\n"
        << " 3. Quit\n";
  }
  ChildProcess world({SIMSERVER_PATH, kMissions + "dogleg.ovl", "--robots", "3", "--start", "AA-Staging",
                      "--goal", "AA-Staging", "--realtime", "--speed-factor", "20", "--max-time", "3000", "--linger",
                      "3000", "--lcm-url", url, "--quiet"},
                     temp_path("robots_world.txt"));
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < 3; ++id)
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{SCOUTS_PATH, "--id", std::to_string(id), "--lcm-url", url, "--realtime", "--seed",
                                 std::to_string(1 + id)},
        temp_path("robots_scout" + std::to_string(id) + ".txt")));
  std::vector<std::string> argv{MLAB_PATH, "run", "--robots", "--lcm-url", url, "--lost-after", "2", "--log",
                                temp_path("robots.lcmlog"), script};
  ChildProcess console(argv, temp_path("robots_mlab.txt"));
  // One robot dies a few wall seconds in; the other two finish.
  std::this_thread::sleep_for(std::chrono::seconds(4));
  robots[2]->signal(SIGKILL);
  const int status = console.wait(std::chrono::seconds(240));
  const std::string out = console.output();
  INFO(out);
  INFO(world.output());
  CHECK(status == 0);
  CHECK(out.find("waiting for 3 robots") != std::string::npos);
  CHECK(out.find("START places simulated robots only") != std::string::npos);
  CHECK(out.find("completed: 4 of 4 steps") != std::string::npos);
  CHECK(out.find("lost at t=") != std::string::npos);
  CHECK(out.find("no heartbeat for") != std::string::npos);
  CHECK(out.find("; last at (") != std::string::npos);
  CHECK(out.find("1 lost") != std::string::npos);
  world.signal(SIGTERM);
  world.wait(std::chrono::seconds(10));
  for (auto& r : robots) {
    r->signal(SIGTERM);
    r->wait(std::chrono::seconds(10));
  }
  std::filesystem::remove_all(dir);
}

// mlab killed outright (SIGKILL) cannot stop the robot processes it started: they stop
// with it (support::stop_with_parent). This test process takes the orphans in
// (PR_SET_CHILD_SUBREAPER), so it sees them end, or finds them still running.
TEST_CASE("the robot processes mlab started end when mlab is killed with SIGKILL") {
  REQUIRE(prctl(PR_SET_CHILD_SUBREAPER, 1) == 0);
  std::vector<std::string> argv{MLAB_PATH, "run", "--lcm-url", lcm_url(17716), "--realtime", "1", kDogleg};
  ChildProcess p(argv, temp_path("killed.txt"));
  // Wait (a hang guard) until the mission runs: the robots are up.
  for (int i = 0; i < 600 && p.output().find("step 1    started") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  INFO(p.output());
  REQUIRE(p.output().find("step 1    started") != std::string::npos);
  p.signal(SIGKILL);
  CHECK(p.wait(std::chrono::seconds(10)) != 0);
  // Every other child of this process now is one of mlab's robots, handed over.
  int ended = 0;
  bool children_left = true;
  for (int i = 0; i < 400 && children_left; ++i) {
    int status = 0;
    const pid_t r = waitpid(-1, &status, WNOHANG);
    if (r > 0) {
      ++ended;
      continue;
    }
    children_left = !(r < 0 && errno == ECHILD);
    if (children_left) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  CHECK_FALSE(children_left);
  CHECK(ended == 4);  // dogleg's four scouts
  REQUIRE(prctl(PR_SET_CHILD_SUBREAPER, 0) == 0);
}

// --fault: the robot processes' traffic under loss, a robot cut off, a robot killed.
// In lockstep a lost perception or command is sent again (--resend-after), so a run
// under loss gives the trajectory of one without.
TEST_CASE("dogleg under 20% loss of perceptions and commands completes with the trajectory of a run without") {
  const Run inproc = mlab({"run", "--inproc", "--quiet", kDogleg}, "dogleg_lossless");
  const Run lossy = mlab({"run", "--quiet", "--fault", "loss=0.2", "--resend-after", "0.005", kDogleg}, "dogleg_loss");
  require_completed(lossy, "6 of 6");
  CHECK(hash_of(lossy.output) == hash_of(inproc.output));
  CHECK(value_after(lossy.output, "mlab: faults:") != "0");
  CHECK(lossy.output.find("0 commands missed") != std::string::npos);
}

TEST_CASE("a robot killed mid-mission, or cut off from the network, is lost and the others complete the mission") {
  const std::string log = temp_path("dogleg_kill.lcmlog");
  const Run killed =
      mlab({"run", "--quiet", "--fault", "kill=scouts-2-1@100", "--fault", "loss=0.05", "--resend-after", "0.005",
            "--log", log, kDogleg},
           "dogleg_kill");
  require_completed(killed, "6 of 6");
  CHECK(killed.output.find("mlab: fault: robot 2 killed at t=100") != std::string::npos);
  // The run's log says what was done to it: the plan, the kill, the tally.
  const auto faults = cohort::mlab::test::read_messages<cohort::lcmt_fault_event>(
      log, [](const std::string& c) { return c == "COHORT/MLAB/FAULT"; });
  REQUIRE(faults.size() == 4);
  CHECK(faults[0].event == cohort::lcmt_fault_event::EVENT_PLANNED);
  CHECK(faults[0].text == "loss=0.05");
  CHECK(faults[0].seed == 1);
  CHECK(faults[1].text == "kill=robot 2@100");
  CHECK(faults[2].event == cohort::lcmt_fault_event::EVENT_CARRIED_OUT);
  CHECK(faults[2].robot_id == 2);
  CHECK(faults[2].text == "robot 2 killed");
  CHECK(faults[2].mission_time_s >= 100.0);
  CHECK(faults[3].event == cohort::lcmt_fault_event::EVENT_TALLY);
  CHECK(faults[3].text.find("perceptions and commands dropped") != std::string::npos);
  std::filesystem::remove(log);
  CHECK(killed.output.find("mlab: robot 2 lost at t=") != std::string::npos);
  CHECK(killed.output.find("4 robots, 1 lost") != std::string::npos);
  const Run cut = mlab({"run", "--quiet", "--fault", "partition=1@50..1000", kDogleg}, "dogleg_partition");
  require_completed(cut, "6 of 6");
  CHECK(cut.output.find("mlab: robot 1 lost at t=50") != std::string::npos);
  CHECK(cut.output.find("4 robots, 1 lost") != std::string::npos);
}

TEST_CASE("a fault mlab cannot read, or one for a run without robot processes, is refused") {
  const Run bad = mlab({"run", "--fault", "kill=scouts-9-9@10", kDogleg}, "fault_unknown");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("mlab: --fault 'kill=scouts-9-9@10': no robot 'scouts-9-9' in the run") != std::string::npos);
  const Run inproc = mlab({"run", "--inproc", "--fault", "loss=0.1", kDogleg}, "fault_inproc");
  CHECK(inproc.status == 2);
  CHECK(inproc.output.find("--fault loss, partition, kill and freeze go into the robot processes' traffic") !=
        std::string::npos);
}

// The formation missions, from the corpus, under loss and with a robot killed.
TEST_CASE("example_formation and example_turn complete under 20% loss, and with one robot killed") {
  const auto demos = corpus_demos();
  if (!demos) return;
  for (const std::string mission : {"example_formation", "example_turn"}) {
    INFO(mission);
    const Run inproc = mlab({"run", "--inproc", "--quiet", *demos + mission}, mission + "_lossless");
    const Run lossy =
        mlab({"run", "--quiet", "--fault", "loss=0.2", "--resend-after", "0.005", *demos + mission}, mission + "_loss");
    CHECK(lossy.status == 0);
    CHECK(hash_of(lossy.output) == hash_of(inproc.output));
    const Run killed = mlab({"run", "--quiet", "--fault", "kill=1@60", *demos + mission}, mission + "_kill");
    CHECK(killed.status == 0);
    CHECK(killed.output.find("completed:") != std::string::npos);
    CHECK(killed.output.find("mlab: robot 1 lost at t=") != std::string::npos);
    CHECK(killed.output.find(" robots, 1 lost") != std::string::npos);
  }
}

// The teammates' reports late (the UGVs' radios): the same robots steer by where their
// teammates were, so the run differs, and its formation is measured.
TEST_CASE("teammates' position reports 3 s late change the run, which still completes and reports its formation") {
  const Run prompt = mlab({"run", "--inproc", "--quiet", kDogleg}, "dogleg_prompt");
  const Run late = mlab({"run", "--inproc", "--quiet", "--fault", "teammates-latency=3", kDogleg}, "dogleg_late");
  require_completed(late, "6 of 6");
  CHECK(hash_of(late.output) != hash_of(prompt.output));
  CHECK(prompt.output.find("mlab: formation error mean ") != std::string::npos);
  CHECK(late.output.find("mlab: formation error mean ") != std::string::npos);
  // Steering by stale positions, the unit takes longer (dogleg: 449.3 s, 525.8 s).
  CHECK(mission_seconds(late.output) > mission_seconds(prompt.output));
}

// Malformed traffic in a live run: while dogleg runs with robot processes, a stranger
// on the run's LCM sends the robots and the server real messages of the run bent out
// of shape (lengths made huge behind a valid fingerprint, bytes flipped, cut short,
// NaN in their numbers) and old ones again. The mission completes, no robot is lost,
// and every process ends well.
TEST_CASE("a live run given corrupt, truncated, NaN and replayed messages completes, and nothing crashes") {
  const std::string url = lcm_url(17719);
  ChildProcess run({MLAB_PATH, "run", "--lcm-url", url, kDogleg}, temp_path("malformed.txt"));
  // The run's port and its four robots' links (their perceptions and commands).
  std::vector<std::unique_ptr<::lcm::LCM>> buses;
  buses.push_back(std::make_unique<::lcm::LCM>(url));
  for (int id = 0; id < 4; ++id) {
    std::string link;
    REQUIRE(cohort::lcmtypes::robot_link_url(url, id, &link));
    buses.push_back(std::make_unique<::lcm::LCM>(link));
  }
  for (const auto& b : buses) REQUIRE(b->good());
  // What the run says, kept as it went by, with the bus it came on.
  struct Heard {
    ::lcm::LCM* bus = nullptr;
    std::vector<std::tuple<::lcm::LCM*, std::string, std::vector<std::uint8_t>>>* messages = nullptr;
    void on(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
      if (messages->size() >= 400) return;
      const auto* bytes = static_cast<const std::uint8_t*>(rb->data);
      messages->emplace_back(bus, channel, std::vector<std::uint8_t>(bytes, bytes + rb->data_size));
    }
  };
  std::vector<std::tuple<::lcm::LCM*, std::string, std::vector<std::uint8_t>>> messages;
  std::vector<Heard> taps(buses.size());
  for (std::size_t i = 0; i < buses.size(); ++i) {
    taps[i] = {buses[i].get(), &messages};
    buses[i]->subscribe("COHORT/ROBOT/.*/(PERCEPTION|COMMAND|MISSION)", &Heard::on, &taps[i]);
  }
  for (int i = 0; i < 3000 && messages.size() < 200; ++i)
    for (const auto& b : buses) b->handleTimeout(2);
  REQUIRE(messages.size() >= 200);
  struct {
    std::vector<std::pair<std::string, std::vector<std::uint8_t>>> messages;
  } heard;
  std::vector<::lcm::LCM*> came_on;
  for (auto& [bus, channel, bytes] : messages) {
    heard.messages.emplace_back(channel, bytes);
    came_on.push_back(bus);
  }
  std::uint64_t state = 12345;  // the bending's own seeded draws
  auto draw = [&state](std::uint64_t n) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (state >> 33) % n;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t sent = 0;
  for (int round = 0; run.running() && round < 4000; ++round) {
    const std::size_t pick = draw(heard.messages.size());
    const auto& [channel, original] = heard.messages[pick];
    std::vector<std::uint8_t> bytes = original;
    switch (round % 5) {
      case 0:  // a length made huge: 0x7fffffff over 4 bytes past the fingerprint
        if (bytes.size() > 12) {
          const auto at = 8 + draw(bytes.size() - 12);
          for (int k = 0; k < 4; ++k) bytes[at + static_cast<std::size_t>(k)] = k == 0 ? 0x7f : 0xff;
        }
        break;
      case 1:  // bytes flipped
        for (int k = 0; k < 4; ++k) bytes[8 + draw(bytes.size() - 8)] ^= static_cast<std::uint8_t>(1 + draw(255));
        break;
      case 2:  // cut short
        bytes.resize(draw(bytes.size()));
        break;
      case 3: {  // NaN in the numbers, re-encoded whole
        if (channel.find("PERCEPTION") != std::string::npos) {
          cohort::lcmt_perception m;
          if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) break;
          m.pose.position_m.x = nan;
          m.speed_mps = -nan;
          bytes.assign(static_cast<std::size_t>(m.getEncodedSize()), 0);
          m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        } else if (channel.find("COMMAND") != std::string::npos) {
          cohort::lcmt_command m;
          if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) break;
          m.velocity_mps.y = nan;
          m.perception_time_s = nan;
          bytes.assign(static_cast<std::size_t>(m.getEncodedSize()), 0);
          m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        } else {
          cohort::lcmt_mission_step m;
          if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) break;
          m.goal_m.x = nan;
          bytes.assign(static_cast<std::size_t>(m.getEncodedSize()), 0);
          m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        }
        break;
      }
      default:  // an old message again, as it was
        break;
    }
    came_on[pick]->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const int status = run.wait(std::chrono::seconds(600));
  const std::string out = run.output();
  INFO(out);
  INFO(sent << " bent messages sent");
  CHECK(sent > 500);
  CHECK(status == 0);
  CHECK(steps_of(out) == "6 of 6");
  CHECK(out.find("4 robots, 0 lost") != std::string::npos);
  CHECK(out.find("terminate called") == std::string::npos);
  CHECK(out.find("exited with") == std::string::npos);
}

// The report's remedy: teammates from the robots' own sensors (--teammates sensed). The
// mission completes, and late reports change nothing, for none are used.
TEST_CASE("with sensed teammates dogleg completes in process, and teammates-latency does not change the run") {
  const Run reported = mlab({"run", "--inproc", "--quiet", kDogleg}, "dogleg_reported");
  const Run sensed = mlab({"run", "--inproc", "--quiet", "--teammates", "sensed", kDogleg}, "dogleg_sensed");
  const Run sensed_late = mlab({"run", "--inproc", "--quiet", "--teammates", "sensed", "--fault", "teammates-latency=7",
                                kDogleg},
                               "dogleg_sensed_late");
  require_completed(sensed, "6 of 6");
  CHECK(hash_of(sensed.output) != hash_of(reported.output));
  CHECK(hash_of(sensed_late.output) == hash_of(sensed.output));
  const Run bad = mlab({"run", "--inproc", "--quiet", "--teammates", "seen", kDogleg}, "dogleg_seen");
  CHECK(bad.status == 2);
}
