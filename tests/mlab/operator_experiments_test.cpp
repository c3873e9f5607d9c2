// The report's teleautonomy experiments (section 3.1, Figures 13 and 14), scripted
// with the operator scripts the project ships (missions/operators/), on the corpus's
// missions: box and tech-demo4 complete with the joystick, faster than without it;
// squeeze completes once Aggressiveness is raised. The scouts run as the original
// robot in each script: without avoid-past.

#include "child_process.hpp"
#include "corpus.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

using cohort::test::ChildProcess;

namespace {

const std::string kOperators = std::string(COHORT_MISSIONS_DIR) + "/operators/";
const std::string kScoutsPersonality = std::string(COHORT_ROBOTS_DIR) + "/scouts.personality";

std::optional<std::string> corpus_demos() {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return std::nullopt;
  return (*corpus / "mlab-2.0_demos").string() + "/";
}

struct Run {
  int status = -1;
  std::string output;
};

Run mlab(std::vector<std::string> args, const std::string& tag) {
  std::vector<std::string> argv{MLAB_PATH, "run", "--inproc"};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto log = std::filesystem::temp_directory_path() / ("cohort_experiment_" + tag + "_" + std::to_string(getpid()));
  ChildProcess p(argv, log.string());
  Run r;
  r.status = p.wait(std::chrono::seconds(300));
  r.output = p.output();
  return r;
}

// The mission time at which step `label` was done ("mlab: step 2    done     t=283.0 s").
double done_at(const std::string& output, const std::string& label) {
  std::string head = "mlab: step " + label;
  head.resize(std::max<std::size_t>(head.size(), 15), ' ');
  const auto at = output.find(head + " done     t=");
  REQUIRE(at != std::string::npos);
  return std::stod(output.substr(at + head.size() + 12));
}

// "completed: 6 of 6 steps in 320.0 s simulated": the mission time.
double mission_time(const std::string& output) {
  const auto at = output.find(" steps in ");
  REQUIRE(at != std::string::npos);
  return std::stod(output.substr(at + 10));
}

void require_completed(const Run& r) {
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("REFUSED") == std::string::npos);
  CHECK(r.output.find("collisions robot-obstacle 0, robot-robot 0") != std::string::npos);
}

}  // namespace

TEST_CASE("box: the operator steers the team out of the box canyon, and it completes faster than without the joystick") {
  const auto demos = corpus_demos();
  if (!demos) return;
  const Run steered = mlab({"--operator", kOperators + "box.op", *demos + "box"}, "box");
  require_completed(steered);
  CHECK(steered.output.find("completed: 6 of 6 steps") != std::string::npos);
  // Without the joystick the scouts leave the canyon only by avoid-past, much later
  // (and without avoid-past, as the script's robot, not at all: missions_test.cpp).
  const Run alone = mlab({"--quiet", *demos + "box"}, "box_alone");
  REQUIRE(alone.status == 0);
  INFO(steered.output);
  CHECK(done_at(steered.output, "2") < 0.5 * mission_time(alone.output));
  CHECK(mission_time(steered.output) < mission_time(alone.output));
}

TEST_CASE("tech-demo4: the operator steers the team around the wall, continues the OCCUPY steps, and it completes faster") {
  const auto demos = corpus_demos();
  if (!demos) return;
  const Run steered = mlab({"--operator", kOperators + "tech-demo4.op", *demos + "tech-demo4"}, "td4");
  require_completed(steered);
  CHECK(steered.output.find("completed: 14 of 14 steps") != std::string::npos);
  CHECK(steered.output.find("scouts OCCUPY AA-AA1 (diamond), until continue") != std::string::npos);
  const Run alone = mlab({"--quiet", *demos + "tech-demo4"}, "td4_alone");
  REQUIRE(alone.status == 0);
  INFO(steered.output);
  CHECK(done_at(steered.output, "8") < 0.5 * mission_time(alone.output));
  CHECK(mission_time(steered.output) < mission_time(alone.output));
}

TEST_CASE("squeeze: the team, stuck at the posts without avoid-past, squeezes through once Aggressiveness is raised") {
  const auto demos = corpus_demos();
  if (!demos) return;
  const Run raised =
      mlab({"--personality", kScoutsPersonality, "--operator", kOperators + "squeeze.op", *demos + "squeeze"}, "sq");
  require_completed(raised);
  CHECK(raised.output.find("personality Aggressiveness 0.9") != std::string::npos);
  CHECK(raised.output.find("completed: 6 of 6 steps") != std::string::npos);
  CHECK(done_at(raised.output, "2") > 150.0);  // through the posts after the slider moved
  // The same operator without the slider: the team stays at the posts.
  const auto path = std::filesystem::temp_directory_path() / ("cohort_squeeze_" + std::to_string(getpid()) + ".op");
  {
    std::ofstream(path) << "at 0 param navigation_avoid_past_gain 0\nat 240 continue\n";
  }
  const Run stuck = mlab({"--personality", kScoutsPersonality, "--operator", path.string(), "--step-timeout", "900",
                          *demos + "squeeze"},
                         "sq_stuck");
  INFO(stuck.output);
  CHECK(stuck.status == 1);
  CHECK(stuck.output.find("step 2    FAILED") != std::string::npos);
}
