// The operator in runs of the mlab executable (docs/operator.md): a scripted
// joystick steers the team, or one unit; param and personality change what robot
// processes report; every action is in the run's log with its mission time and
// outcome; a run with an operator repeats bit for bit in process and as processes.

#include "child_process.hpp"
#include "run_log_reader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using cohort::test::ChildProcess;
using cohort::test::value_after;
using namespace cohort::mlab::test;

namespace {

const std::string kTestData = std::string(COHORT_OPERATOR_TESTDATA_DIR) + "/";
const std::string kRun = kTestData + "run.cmdl";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_operator_" + name + "_" + std::to_string(getpid())))
      .string();
}

std::string lcm_url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

// An operator script in a temporary file.
std::string script(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name + ".op");
  std::ofstream(path) << text;
  return path;
}

struct Run {
  int status = -1;
  std::string output;
  std::string log;
};

Run mlab(std::vector<std::string> args, const std::string& tag) {
  Run r;
  r.log = temp_path(tag + ".lcmlog");
  std::vector<std::string> argv{MLAB_PATH, "run", "--log", r.log};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, temp_path(tag + ".txt"));
  r.status = p.wait(std::chrono::seconds(300));
  r.output = p.output();
  return r;
}

}  // namespace

TEST_CASE("a scripted joystick pushed east turns the team east, and released the team goes on to its goal") {
  const Run plain = mlab({"--inproc", kRun}, "plain");
  const Run steered = mlab({"--inproc", "--operator", script("east", "at 0 joystick 1 0\nat 30 joystick off\n"), kRun},
                           "east");
  INFO(steered.output);
  REQUIRE(plain.status == 0);
  REQUIRE(steered.status == 0);
  CHECK(steered.output.find("mlab: operator  t=0.0 s  joystick 1 0") != std::string::npos);
  CHECK(steered.output.find("mlab: operator  t=30.0 s  joystick off") != std::string::npos);
  const auto before = mean_position(state_at(plain.log, 30), {0, 1, 2, 3});
  const auto after = mean_position(state_at(steered.log, 30), {0, 1, 2, 3});
  CHECK(after.first - before.first > 40.0);
  CHECK(value_after(steered.output, "trajectory hash") != value_after(plain.output, "trajectory hash"));
}

TEST_CASE("a joystick for one unit steers that unit's robots, not the others'") {
  const Run plain = mlab({"--inproc", kRun}, "unit_plain");
  const Run steered =
      mlab({"--inproc", "--operator", script("alpha", "at 0 joystick -1 0 unit alpha\nat 20 joystick off unit alpha\n"),
            kRun},
           "alpha");
  INFO(steered.output);
  REQUIRE(steered.status == 0);
  const auto alpha_before = mean_position(state_at(plain.log, 20), {0, 1});
  const auto alpha_after = mean_position(state_at(steered.log, 20), {0, 1});
  const auto bravo_before = mean_position(state_at(plain.log, 20), {2, 3});
  const auto bravo_after = mean_position(state_at(steered.log, 20), {2, 3});
  CHECK(alpha_before.first - alpha_after.first > 30.0);  // west
  CHECK(std::abs(bravo_after.first - bravo_before.first) < 0.5 * (alpha_before.first - alpha_after.first));
}

TEST_CASE("every operator action is in the run's log with its mission time, its origin and its outcome") {
  const std::string op = script("logged", "at 2 joystick 0.5 0\nat 4 joystick off\nat 6 continue\nat 8 pause\n");
  const Run r = mlab({"--inproc", "--operator", op, kRun}, "logged");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto records = operator_records(r.log);
  REQUIRE(records.size() == 4);
  CHECK(records[0].text == "joystick 0.5 0");
  CHECK(records[0].mission_time_s == 2.0);
  CHECK(records[0].origin == op + ":1");
  CHECK(records[0].accepted);
  CHECK(records[0].has_position);
  CHECK(records[1].text == "joystick off");
  CHECK(records[1].mission_time_s == 4.0);
  // Refused, with the reason, and the run goes on.
  CHECK(records[2].text == "continue");
  CHECK_FALSE(records[2].accepted);
  CHECK(records[2].reason == "step 1 does not wait for the operator (OCCUPY without UNTIL and TELOP do)");
  CHECK(records[3].text == "pause");
  CHECK_FALSE(records[3].accepted);
  CHECK(r.output.find("REFUSED: this run has no pacing to pause") != std::string::npos);
  // The joystick as a bus would carry it, one message for the team's unit.
  const auto teleops = read_messages<cohort::lcmt_teleautonomy>(
      r.log, [](const std::string& c) { return c == "COHORT/TEAM/team/TELEOP"; });
  REQUIRE(teleops.size() == 2);
  CHECK(teleops[0].active);
  CHECK(teleops[0].magnitude == 0.5);
  CHECK(teleops[0].direction.x == 1.0);
  CHECK_FALSE(teleops[1].active);
}

TEST_CASE("param and personality change the parameters robot processes report in their status") {
  // The robots report every 0.2 s of their wall clock: a long mission (dogleg, 449 s
  // simulated) leaves each window many reports.
  const std::string op =
      script("params", "at 30 param navigation_move_to_goal_gain 1.25\nat 250 personality Aggressiveness 1\n");
  const Run r = mlab({"--lcm-url", lcm_url(7741), "--operator", op, "--personality", kTestData + "personality_file",
                      std::string(COHORT_MISSIONS_DIR) + "/dogleg"},
                     "params");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("mlab: personality " + kTestData + "personality_file (2 traits)") != std::string::npos);
  // The move-to-goal gain each robot reports, with the perception time it stepped on.
  int base = 0, param = 0, slider = 0;
  std::map<int, double> last;
  for (const auto& s : statuses(r.log))
    for (int i = 0; i < s.num_active_behaviors; ++i) {
      if (s.active_behaviors[static_cast<std::size_t>(i)] != "move_to_goal") continue;
      const double gain = s.active_gains[static_cast<std::size_t>(i)];
      const double t = s.perception_time_s;
      INFO("robot " << s.robot_id << " at t=" << t);
      if (t < 29.9) CHECK(gain == 0.8);
      if (t > 30.2 && t < 249.9) CHECK(gain == 1.25);
      if (t > 250.2) CHECK(gain == 1.6);  // the slider at its right end: twice its base, 0.8
      base += t < 29.9;
      param += t > 30.2 && t < 249.9;
      slider += t > 250.2;
      last[s.robot_id] = gain;
    }
  CHECK(param > 0);
  CHECK(slider > 0);
  REQUIRE(last.size() == 4);
  for (const auto& [id, gain] : last) CHECK(gain == 1.6);
}

TEST_CASE("param and personality change the run itself, and robot processes apply them at the same tick") {
  const std::string op = script("tick", "at 5 param navigation_move_to_goal_gain 0.3\nat 9 personality Wanderlust 1\n");
  const Run plain = mlab({"--inproc", kRun}, "tick_plain");
  const Run inproc = mlab({"--inproc", "--operator", op, kRun}, "tick_inproc");
  const Run processes = mlab({"--lcm-url", lcm_url(7743), "--operator", op, kRun}, "tick_processes");
  INFO(inproc.output);
  INFO(processes.output);
  REQUIRE(plain.status == 0);
  REQUIRE(inproc.status == 0);
  REQUIRE(processes.status == 0);
  const std::string hash = value_after(inproc.output, "trajectory hash");
  CHECK(hash != value_after(plain.output, "trajectory hash"));
  CHECK(hash == value_after(processes.output, "trajectory hash"));
}

TEST_CASE("a run with a scripted operator is the same in process and with robot processes") {
  const std::string op =
      script("same", "at 3 joystick 0.7 0.2\nat 9 param navigation_noise_gain 0\nat 12 joystick off\n"
                     "at 14 personality Wanderlust 0.8\n");
  const Run inproc = mlab({"--inproc", "--operator", op, kRun}, "same_inproc");
  const Run processes = mlab({"--lcm-url", lcm_url(7742), "--operator", op, kRun}, "same_processes");
  INFO(inproc.output);
  INFO(processes.output);
  REQUIRE(inproc.status == 0);
  REQUIRE(processes.status == 0);
  CHECK_FALSE(value_after(inproc.output, "trajectory hash").empty());
  CHECK(value_after(inproc.output, "trajectory hash") == value_after(processes.output, "trajectory hash"));
}

TEST_CASE("an operator script with errors stops mlab run before anything starts") {
  const Run r = mlab({"--inproc", "--operator", script("bad", "at 5 joystick 0 1 unit charlie\n"), kRun}, "bad");
  CHECK(r.status == 1);
  CHECK(r.output.find("error: the mission has no unit 'charlie' (its units: team, alpha, bravo)") != std::string::npos);
  CHECK(r.output.find("mlab: step") == std::string::npos);
  const Run missing = mlab({"--inproc", "--operator", "/nonexistent.op", kRun}, "missing");
  CHECK(missing.status == 2);
  CHECK(missing.output.find("cannot read '/nonexistent.op'") != std::string::npos);
}

TEST_CASE("with an operator, OCCUPY without UNTIL waits for continue, and TELOP hands the unit to the joystick") {
  const std::string op = script("wait", "at 200 continue\nat 200 joystick 1 0 unit alpha\n"
                                        "at 260 continue\nat 260 joystick off unit alpha\n");
  const Run r = mlab({"--inproc", "--operator", op, kTestData + "wait.cmdl"}, "wait");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("team OCCUPY PP-North, until continue") != std::string::npos);
  CHECK(r.output.find("mlab: step 2    done     t=200.0 s") != std::string::npos);
  CHECK(r.output.find("alpha TELOP, until continue") != std::string::npos);
  CHECK(r.output.find("mlab: step 3    done     t=260.0 s") != std::string::npos);
  CHECK(r.output.find("completed: 5 of 5 steps") != std::string::npos);
  // The joystick drove alpha east while TELOP had it; bravo held PP-North.
  const auto alpha_from = mean_position(state_at(r.log, 200), {0, 1});
  const auto alpha_to = mean_position(state_at(r.log, 260), {0, 1});
  const auto bravo_from = mean_position(state_at(r.log, 200), {2, 3});
  const auto bravo_to = mean_position(state_at(r.log, 260), {2, 3});
  CHECK(alpha_to.first - alpha_from.first > 100.0);
  CHECK(std::hypot(bravo_to.first - bravo_from.first, bravo_to.second - bravo_from.second) < 20.0);
}

TEST_CASE("without an operator, OCCUPY is done once the unit holds the point and TELOP is left out, as before") {
  const Run r = mlab({"--inproc", kTestData + "wait.cmdl"}, "headless");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("warning: TELOP is skipped: it needs an operator, and this run has none") != std::string::npos);
  CHECK(r.output.find("until continue") == std::string::npos);
  CHECK(r.output.find("completed: 5 of 5 steps") != std::string::npos);
}

TEST_CASE("a run that listens takes mlab send's actions, and the operator's continue ends the step that waits") {
  const std::string url = lcm_url(7744);
  const std::string log = temp_path("listen.lcmlog");
  // Mission time runs on while the step waits: a step timeout far away.
  ChildProcess run({MLAB_PATH, "run", "--inproc", "--listen", "--lcm-url", url, "--log", log, "--step-timeout",
                    "100000000", "--max-time", "1000000000", kTestData + "wait.cmdl"},
                   temp_path("listen.txt"));
  auto send = [&](const std::string& words) {
    std::vector<std::string> argv{MLAB_PATH, "send", "--lcm-url", url, "--wait", "2"};
    for (std::size_t b = 0, e; b < words.size(); b = e + 1) {
      e = words.find(' ', b);
      if (e == std::string::npos) e = words.size();
      argv.push_back(words.substr(b, e - b));
    }
    ChildProcess p(argv, temp_path("send.txt"));
    Run r;
    r.status = p.wait(std::chrono::seconds(30));
    r.output = p.output();
    return r;
  };
  // The run answers once it is listening (its first turns come after the plan is read).
  Run first;
  for (int attempt = 0; attempt < 20 && first.status != 0; ++attempt) first = send("joystick 0 -0.5 unit bravo");
  INFO(first.output);
  REQUIRE(first.status == 0);
  CHECK(first.output.find("joystick 0 -0.5 unit bravo  (send ") != std::string::npos);
  const Run refused = send("param navigation_swirl_gain 1");
  CHECK(refused.status == 1);
  CHECK(refused.output.find("refused: the robots have no parameter 'navigation_swirl_gain'") != std::string::npos);
  const Run usage = send("joystick 2 0");
  CHECK(usage.status == 2);
  // OCCUPY waits until the operator says continue, however long that takes; then TELOP.
  for (const char* words : {"joystick off unit bravo", "continue", "continue"}) {
    const Run s = send(words);
    INFO(words << ": " << s.output);
    CHECK(s.status == 0);
  }
  REQUIRE(run.wait(std::chrono::seconds(60)) == 0);
  INFO(run.output());
  CHECK(run.output().find("completed: 5 of 5 steps") != std::string::npos);
  const auto records = operator_records(log);
  REQUIRE(records.size() >= 5);
  CHECK(records.back().text == "continue");
  CHECK(records.back().accepted);
  std::filesystem::remove(log);  // a waiting run logs many ticks
}

TEST_CASE("mlab replay prints what the operator did and marks it on the trails, as the run's own picture does") {
  const std::string svg = temp_path("run.svg"), replayed = temp_path("replay.svg");
  const std::string op = script("replay", "at 10 joystick 1 0\nat 20 joystick off\nat 25 pause\n");
  const Run r = mlab({"--inproc", "--operator", op, "--svg", svg, kRun}, "replay_run");
  INFO(r.output);
  REQUIRE(r.status == 0);
  ChildProcess p({MLAB_PATH, "replay", r.log, "--svg", replayed}, temp_path("replay.txt"));
  REQUIRE(p.wait(std::chrono::seconds(60)) == 0);
  const std::string out = p.output();
  INFO(out);
  CHECK(out.find("mlab: operator  t=10.0 s  joystick 1 0  (" + op + ":1)") != std::string::npos);
  CHECK(out.find("mlab: operator  t=25.0 s  pause  (" + op + ":3)  REFUSED: this run has no pacing") !=
        std::string::npos);
  CHECK(out.find("3 operator actions; mission completed") != std::string::npos);
  for (const std::string& picture : {svg, replayed}) {
    std::ifstream in(picture);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(picture);
    CHECK(text.find(">1: 10 s  joystick 1 0</text>") != std::string::npos);
    CHECK(text.find(">2: 20 s  joystick off</text>") != std::string::npos);
    CHECK(text.find("pause") == std::string::npos);  // refused: nothing to mark
  }
}

TEST_CASE("the actions a run's log records, saved as an operator script, give the same run again") {
  // Live actions (mlab send) at whatever ticks they came, then the script replay writes.
  const std::string url = lcm_url(7746);
  const std::string first_log = temp_path("saved_first.lcmlog");
  ChildProcess run({MLAB_PATH, "run", "--inproc", "--listen", "--lcm-url", url, "--log", first_log, "--step-timeout",
                    "100000000", "--max-time", "1000000000", kTestData + "wait.cmdl"},
                   temp_path("saved_first.txt"));
  auto send = [&](std::vector<std::string> words) {
    std::vector<std::string> argv{MLAB_PATH, "send", "--lcm-url", url, "--wait", "2"};
    argv.insert(argv.end(), words.begin(), words.end());
    ChildProcess p(argv, temp_path("saved_send.txt"));
    return p.wait(std::chrono::seconds(30));
  };
  int status = 1;
  for (int attempt = 0; attempt < 20 && status != 0; ++attempt) status = send({"joystick", "0.5", "0.5", "unit", "bravo"});
  REQUIRE(status == 0);
  REQUIRE(send({"personality", "Wanderlust", "0.7"}) == 0);
  REQUIRE(send({"continue"}) == 0);
  REQUIRE(send({"joystick", "off", "unit", "bravo"}) == 0);
  REQUIRE(send({"continue"}) == 0);
  REQUIRE(run.wait(std::chrono::seconds(60)) == 0);
  const std::string first = run.output();
  const std::string saved = temp_path("saved.op");
  ChildProcess replay({MLAB_PATH, "replay", first_log, "--operator-script", saved}, temp_path("saved_replay.txt"));
  REQUIRE(replay.wait(std::chrono::seconds(60)) == 0);
  std::ifstream in(saved);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO(text);
  CHECK(text.find(" joystick 0.5 0.5 unit bravo  # send ") != std::string::npos);
  // Run again with the saved script (and the same time limits): the same trajectory, bit for bit.
  const Run again = mlab({"--inproc", "--operator", saved, "--step-timeout", "100000000", "--max-time", "1000000000",
                          kTestData + "wait.cmdl"},
                         "saved_again");
  INFO(first);
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK(value_after(again.output, "trajectory hash") == value_after(first, "trajectory hash"));
  // Waiting runs log many ticks.
  std::filesystem::remove(first_log);
  std::filesystem::remove(again.log);
}

TEST_CASE("robots with a CDL-declared personality move a declared trait, and say which changes they refuse") {
  // examples/temperament's rovers declare Boldness (move_to_goal_gain 1, weight 1) and
  // Restlessness; run.cmdl's personality_file beside it adds Aggressiveness and
  // Wanderlust, which move keys the rovers do not have.
  const std::string op = script("declared", "at 5 personality Boldness 1\nat 8 param no_such_key 1\n"
                                            "at 10 personality Aggressiveness 1\n");
  const Run r = mlab({"--lcm-url", lcm_url(7747), "--operator", op, "--robot", std::string("ROBOT=") + TEMPERAMENT_PATH,
                      kRun},
                     "declared");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("mlab: operator  t=5.0 s  personality Boldness 1") != std::string::npos);
  // What each rover reports: its traits (the file's, then its own) and the keys Boldness moved.
  std::map<int, cohort::lcmt_robot_status> last;
  for (const auto& s : statuses(r.log))
    if (s.perception_time_s > 5.2) last[s.robot_id] = s;
  REQUIRE(last.size() == 4);
  for (const auto& [id, s] : last) {
    INFO("robot " << id);
    std::map<std::string, double> parameters;
    for (std::size_t i = 0; i < s.parameter_keys.size(); ++i) parameters[s.parameter_keys[i]] = s.parameter_values[i];
    CHECK(parameters["move_to_goal_gain"] == 2.0);          // twice its default at the right end
    CHECK(parameters["avoid_obstacle_sphere"] == Approx(12.0));  // 20 * (1 - 0.4)
    std::map<std::string, double> traits;
    for (const auto& t : s.traits) traits[t.name] = t.position;
    CHECK(traits == std::map<std::string, double>{{"Aggressiveness", 0.5}, {"Boldness", 1.0}, {"Restlessness", 0.5},
                                                  {"Wanderlust", 0.5}});
  }
  // The key and the file's trait the rovers do not have: refused by each, and said so.
  CHECK(r.output.find("param no_such_key 1  (robot 0)  REFUSED: robot 0 refused it: unknown parameter") !=
        std::string::npos);
  CHECK(r.output.find("personality Aggressiveness 1  (robot 3)  REFUSED: robot 3 refused it: slider "
                      "'Aggressiveness' drives unknown parameter navigation_move_to_goal_gain") != std::string::npos);
  int refusals = 0;
  for (const auto& record : operator_records(r.log))
    if (!record.accepted && record.origin.rfind("robot ", 0) == 0) ++refusals;
  CHECK(refusals == 8);
}

TEST_CASE("with a team key robot processes take the operator's signed changes at the same tick as without one") {
  const std::string key = temp_path("team.key");
  std::filesystem::remove(key);
  ChildProcess keygen({MLAB_PATH, "keygen", key}, temp_path("keygen.txt"));
  REQUIRE(keygen.wait(std::chrono::seconds(10)) == 0);
  CHECK((std::filesystem::status(key).permissions() & std::filesystem::perms::all) ==
        (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
  const std::string op = script("keyed", "at 5 param navigation_move_to_goal_gain 0.3\nat 9 personality Wanderlust 1\n");
  const Run inproc = mlab({"--inproc", "--operator", op, kRun}, "keyed_inproc");
  const Run keyed = mlab({"--lcm-url", lcm_url(7748), "--team-key", key, "--operator", op, kRun}, "keyed_processes");
  INFO(keyed.output);
  REQUIRE(inproc.status == 0);
  REQUIRE(keyed.status == 0);
  CHECK(value_after(keyed.output, "trajectory hash") == value_after(inproc.output, "trajectory hash"));
  CHECK(keyed.output.find("mlab: team key: mlab refused 0 unsigned, 0 forged, 0 replayed") != std::string::npos);
  CHECK(keyed.output.find("the robots refused 0 unsigned, 0 forged, 0 replayed") != std::string::npos);
  CHECK(inproc.output.find("team key") == std::string::npos);
  std::filesystem::remove(key);
}

TEST_CASE("mlab keygen will not overwrite a key, and a key file that is missing, open to others or no key is refused") {
  const std::string key = temp_path("refused.key");
  std::filesystem::remove(key);
  const auto status_of = [](std::vector<std::string> argv, const std::string& tag, std::string* output) {
    ChildProcess p(std::move(argv), temp_path(tag + ".txt"));
    const int status = p.wait(std::chrono::seconds(30));
    *output = p.output();
    return status;
  };
  std::string out;
  REQUIRE(status_of({MLAB_PATH, "keygen", key}, "keygen1", &out) == 0);
  CHECK(status_of({MLAB_PATH, "keygen", key}, "keygen2", &out) == 2);
  CHECK(out.find("mlab: keygen: '" + key + "' exists (--force replaces it)") != std::string::npos);
  CHECK(status_of({MLAB_PATH, "keygen", "--force", key}, "keygen3", &out) == 0);
  std::filesystem::permissions(key, std::filesystem::perms::group_read, std::filesystem::perm_options::add);
  CHECK(status_of({MLAB_PATH, "run", "--inproc", "--team-key", key, kRun}, "open_key", &out) == 1);
  CHECK(out.find("is readable or writable by its group or others (chmod 600 it)") != std::string::npos);
  CHECK(status_of({TEMPERAMENT_PATH, "--id", "0", "--team-key", key}, "open_key_robot", &out) == 1);
  CHECK(out.find("--team-key: team key '" + key + "' is readable or writable") != std::string::npos);
  std::filesystem::remove(key);
  { std::ofstream(key) << "not a key\n"; }
  std::filesystem::permissions(key, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::replace);
  CHECK(status_of({MLAB_PATH, "send", "--team-key", key, "continue"}, "bad_key", &out) == 1);
  CHECK(out.find("is not a key: it must hold 64 hexadecimal digits") != std::string::npos);
  std::filesystem::remove(key);
  CHECK(status_of({MLAB_PATH, "run", "--inproc", "--team-key", key, kRun}, "missing_key", &out) == 2);
  CHECK(out.find("mlab: --team-key: cannot read team key '" + key + "'") != std::string::npos);
  CHECK(status_of({TEMPERAMENT_PATH, "--id", "0", "--team-key", key}, "missing_key_robot", &out) == 2);
}
