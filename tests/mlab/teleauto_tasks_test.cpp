// The report's teleautonomy tasks (section 3.1) as missions of the mlab executable:
// foraging (missions/forage, examples/forager), grazing (missions/graze,
// examples/grazer) and herding (missions/herd, examples/herd), each with and without
// its scripted operator (missions/operators/*.op). Each completes its mission, and
// the metrics scored from the run's log say it did its task; a run repeats, hash and
// metrics alike.

#include "child_process.hpp"
#include "cohort/mlab/experiment/metrics.hpp"
#include "cohort/mlab/experiment/run_trace.hpp"
#include "experiment/teleauto_metrics.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

using cohort::test::ChildProcess;
using namespace cohort::mlab::experiment;

namespace {

struct Run {
  int status = -1;
  std::string output;
  TeleautoMetrics metrics;
  cohort::mlab::RunTrace trace;  ///< What mlab score and mlab experiment read of the log.
};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_teleauto_" + name + "_" + std::to_string(getpid())))
      .string();
}

// `mlab run` of missions/TASK with NEW-ROBOT `robot` mapped to `exe`, with
// missions/operators/TASK.op when `with_operator`; its log scored.
Run run(const std::string& task, const std::string& robot, const std::string& exe, bool with_operator, int seed) {
  const std::string missions = COHORT_MISSIONS_DIR;
  const std::string log = temp_path(task + (with_operator ? "_op" : "") + "_" + std::to_string(seed) + ".lcmlog");
  std::vector<std::string> argv = {MLAB_PATH, "run", "--quiet", "--robot", robot + "=" + exe, "--seed", std::to_string(seed),
                                   "--log", log};
  if (with_operator) {
    argv.push_back("--operator");
    argv.push_back(missions + "/operators/" + task + ".op");
  }
  argv.push_back(missions + "/" + task);
  ChildProcess p(argv, log + ".txt");
  Run r;
  r.status = p.wait(std::chrono::seconds(600));
  r.output = p.output();
  TeleautoLog parsed;
  std::string error;
  INFO(r.output);
  INFO(error);
  REQUIRE(read_teleauto_log(log, &parsed, &error));
  r.metrics = teleauto_metrics(parsed);
  REQUIRE(cohort::mlab::trace_log(log, &r.trace, &error));
  std::filesystem::remove(log);
  std::filesystem::remove(log + ".txt");
  return r;
}

// Every robot had an FSA state on every tick of the log (the world is stepped on
// the robots' commands, which carry it), so its steps sum to the ticks.
void check_states_sum_to_ticks(const TeleautoMetrics& m, std::size_t robots) {
  REQUIRE(m.robots.size() == robots);
  for (const auto& r : m.robots) {
    INFO("robot " << r.robot_id);
    CHECK(r.total == m.ticks);
  }
}

std::int64_t steps_in(const TeleautoMetrics& m, const std::string& state) {
  std::int64_t n = 0;
  for (const auto& r : m.robots) {
    const auto it = r.steps.find(state);
    if (it != r.steps.end()) n += it->second;
  }
  return n;
}

std::string hash_of(const std::string& output) {
  const auto at = output.find("trajectory hash ");
  return at == std::string::npos ? "" : output.substr(at + 16, 16);
}

// The scores, printed with the test's output.
void report(const char* what, const Run& r) {
  std::string states;
  for (const auto& robot : r.metrics.robots)
    for (const auto& [name, n] : robot.steps) states += " " + std::to_string(robot.robot_id) + ":" + name + "=" + std::to_string(n);
  WARN(what << ": ticks " << r.metrics.ticks << ", delivered " << r.metrics.delivered << " of " << r.metrics.attractors
            << " (all at step " << r.metrics.all_delivered_step << "), grazed " << r.metrics.cells_grazed << " of "
            << r.metrics.cells << ", penned " << r.metrics.penned << ";" << states);
}

}  // namespace

TEST_CASE("foragers deliver attractors home, and more of them with the operator's pushes") {
  const Run alone = run("forage", "forager", FORAGER_PATH, false, 1);
  const Run steered = run("forage", "forager", FORAGER_PATH, true, 1);
  for (const Run* r : {&alone, &steered}) {
    INFO(r->output);
    REQUIRE(r->status == 0);
    CHECK(r->output.find("completed: 3 of 3 steps") != std::string::npos);
    CHECK(r->metrics.ticks == 6000);  // 600 s at 10 Hz: every tick's world is in the log
    check_states_sum_to_ticks(r->metrics, 3);
    CHECK(r->metrics.attractors == 10);
    for (const char* state : {"Wander", "Acquire", "Return_home", "Drop"}) CHECK(steps_in(r->metrics, state) > 0);
  }
  report("forage", alone);
  report("forage with the operator", steered);
  CHECK(alone.metrics.delivered >= 3);
  CHECK(steered.metrics.delivered > alone.metrics.delivered);
}

TEST_CASE("mlab score and mlab experiment read the teleautonomy metrics of a run from its log") {
  const Run r = run("forage", "forager", FORAGER_PATH, true, 1);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.trace.completed);
  CHECK(cohort::mlab::find_metric("attractors_delivered")->run(r.trace) == r.metrics.delivered);
  CHECK(r.metrics.delivered >= 1);
  CHECK(cohort::mlab::find_metric("robots_penned")->run(r.trace) == r.metrics.penned);
  CHECK(cohort::mlab::find_metric("grazed_pct")->run(r.trace) == Approx(100.0 * r.metrics.grazed_share));
  REQUIRE(r.trace.robots.size() == r.metrics.robots.size());
  for (std::size_t i = 0; i < r.trace.robots.size(); ++i) {
    CHECK(r.trace.robots[i].id == r.metrics.robots[i].robot_id);
    CHECK(r.trace.robots[i].state_steps == r.metrics.robots[i].steps);
  }
}

TEST_CASE("grazers cover most of the pasture, with and without the operator") {
  for (bool with_operator : {false, true}) {
    const Run r = run("graze", "grazer", GRAZER_PATH, with_operator, 1);
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("completed: 3 of 3 steps") != std::string::npos);
    report(with_operator ? "graze with the operator" : "graze", r);
    CHECK(r.metrics.ticks == 3000);  // 300 s at 10 Hz
    check_states_sum_to_ticks(r.metrics, 3);
    CHECK(steps_in(r.metrics, "Graze") == 3 * r.metrics.ticks);
    CHECK(r.metrics.cells == 400);
    CHECK(r.metrics.grazed_share > 0.5);
  }
}

TEST_CASE("the operator herds the robots into the pen, where they stop, and alone they roam") {
  const Run alone = run("herd", "herd", HERD_PATH, false, 1);
  const Run herded = run("herd", "herd", HERD_PATH, true, 1);
  for (const Run* r : {&alone, &herded}) {
    INFO(r->output);
    REQUIRE(r->status == 0);
    CHECK(r->output.find("completed: 3 of 3 steps") != std::string::npos);
    CHECK(r->metrics.ticks == 6000);  // 600 s at 10 Hz: every tick's world is in the log
    check_states_sum_to_ticks(r->metrics, 4);
  }
  report("herd", alone);
  report("herd with the operator", herded);
  CHECK(herded.metrics.penned >= 3);
  CHECK(steps_in(herded.metrics, "Penned") > 0);
  CHECK(alone.metrics.penned < herded.metrics.penned);
  // A robot that got into the pen stopped there and is in it at the end.
  int stopped = 0;
  for (const auto& robot : herded.metrics.robots) stopped += robot.steps.count("Penned") == 1 ? 1 : 0;
  CHECK(stopped == herded.metrics.penned);
}

TEST_CASE("a task's run repeats: the same trajectory hash and the same metrics") {
  const Run a = run("forage", "forager", FORAGER_PATH, true, 3);
  const Run b = run("forage", "forager", FORAGER_PATH, true, 3);
  const Run other = run("forage", "forager", FORAGER_PATH, true, 4);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  REQUIRE(!hash_of(a.output).empty());
  CHECK(hash_of(a.output) == hash_of(b.output));
  CHECK(hash_of(a.output) != hash_of(other.output));
  CHECK(a.metrics.delivered == b.metrics.delivered);
  CHECK(a.metrics.all_delivered_step == b.metrics.all_delivered_step);
  REQUIRE(a.metrics.robots.size() == b.metrics.robots.size());
  for (std::size_t i = 0; i < a.metrics.robots.size(); ++i) CHECK(a.metrics.robots[i].steps == b.metrics.robots[i].steps);
}
