// `mlab experiment` end to end, the mlab executable run as a user runs it: a small
// experiment's CSV files, the same metrics run to run, an interrupted experiment that
// resumes, a run past its time limit, and spec errors at their place.

#include "child_process.hpp"

#include "cohort/mlab/experiment/csv.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using cohort::mlab::read_csv_row;

namespace {

struct Ran {
  int status = -1;
  std::string output;
};

// `mlab experiment ARGS...`, its stdout and stderr together.
Ran mlab(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv{MLAB_PATH, "experiment"};
  argv.insert(argv.end(), args.begin(), args.end());
  cohort::test::ChildProcess child(argv, log.string());
  REQUIRE(child.pid() > 0);
  Ran r;
  r.status = child.wait(std::chrono::seconds(600));
  r.output = child.output();
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cohort_experiment_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  while (read_csv_row(in, &row)) rows.push_back(row);
  return rows;
}

// 2 formations x 2 references x 3 seeds over a short straight leg, two robots.
const char* kSmallSpec = R"(name = "small"
seeds = { first = 1, count = 3 }
metrics = ["formation_error_m", "out_of_formation_pct", "path_ratio", "time_to_complete_s", "obstacle_collisions"]
max_mission_time_s = 600

[scenario]
kind = "straight"
length_m = 150

[factors]
formation = ["line", "column"]
reference = ["unit-center", "leader"]
team_size = [2]
)";

// The metric columns (after wall_s) of runs.csv, by run id.
std::map<std::string, std::vector<std::string>> metrics_by_run(const std::vector<std::vector<std::string>>& rows) {
  std::map<std::string, std::vector<std::string>> out;
  const auto& h = rows.front();
  const auto wall = static_cast<std::size_t>(std::find(h.begin(), h.end(), "wall_s") - h.begin());
  for (std::size_t i = 1; i < rows.size(); ++i) out[rows[i][0]] = std::vector<std::string>(rows[i].begin() + wall + 1, rows[i].end());
  return out;
}

}  // namespace

TEST_CASE("a 2 x 2 x 3 experiment writes a row a run and a summary row a cell and metric, the same twice") {
  const fs::path d = fresh_dir("small");
  write(d / "small.toml", kSmallSpec);
  const Ran first = mlab({(d / "small.toml").string(), "--out", (d / "a").string(), "--jobs", "2"}, d / "a.txt");
  INFO(first.output);
  REQUIRE(first.status == 0);
  const auto runs = read_csv(d / "a" / "runs.csv");
  REQUIRE(runs.size() == 1 + 12);
  CHECK(runs[0] == std::vector<std::string>{"run", "cell", "formation", "reference", "team_size", "seed", "status",
                                            "wall_s", "formation_error_m", "out_of_formation_pct", "path_ratio",
                                            "time_to_complete_s", "obstacle_collisions"});
  std::map<std::string, int> per_cell;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    REQUIRE(runs[i].size() == runs[0].size());
    ++per_cell[runs[i][1]];
    CHECK(runs[i][6] == "completed");
  }
  CHECK(per_cell == std::map<std::string, int>{{"column-leader-2", 3}, {"column-unit-center-2", 3},
                                               {"line-leader-2", 3}, {"line-unit-center-2", 3}});
  const auto summary = read_csv(d / "a" / "summary.csv");
  REQUIRE(summary.size() == 1 + 4 * 5);
  CHECK(summary[0] == std::vector<std::string>{"cell", "formation", "reference", "team_size", "metric", "runs", "n",
                                               "mean", "sd", "ci95_low", "ci95_high"});
  CHECK(summary[1][0] == "line-unit-center-2");
  CHECK(summary[1][4] == "formation_error_m");
  CHECK(summary[1][5] == "3");
  CHECK(fs::is_regular_file(d / "a" / "report.md"));
  CHECK(fs::is_regular_file(d / "a" / "plots" / "formation_error_m-bars.png"));
  CHECK(fs::is_regular_file(d / "a" / "plots" / "formation_error_m-box.svg"));
  CHECK(fs::is_regular_file(d / "a" / "paths" / "line-leader-2.png"));

  const Ran second = mlab({(d / "small.toml").string(), "--out", (d / "b").string(), "--jobs", "1"}, d / "b.txt");
  INFO(second.output);
  REQUIRE(second.status == 0);
  CHECK(metrics_by_run(read_csv(d / "b" / "runs.csv")) == metrics_by_run(runs));
  // The leader reference measures another station than the unit centre: the cells differ.
  const Ran compare = mlab({"--compare", (d / "a").string(), "line-unit-center-2", "line-leader-2", "--metric",
                            "formation_error_m"}, d / "compare.txt");
  INFO(compare.output);
  CHECK(compare.status == 0);
  CHECK(compare.output.find("Welch's t test") != std::string::npos);
  CHECK(compare.output.find("Mann-Whitney U test") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("an interrupted experiment resumes: the runs with a row are not run again") {
  const fs::path d = fresh_dir("resume");
  write(d / "small.toml", kSmallSpec);
  REQUIRE(mlab({(d / "small.toml").string(), "--out", (d / "out").string()}, d / "first.txt").status == 0);
  // Keep the header and five rows, their wall times marked; the other seven are lost.
  auto rows = read_csv(d / "out" / "runs.csv");
  rows.resize(1 + 5);
  {
    std::ofstream out(d / "out" / "runs.csv");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0) rows[i][7] = "12345";
      cohort::mlab::write_csv_row(rows[i], out);
    }
  }
  const Ran again = mlab({(d / "small.toml").string(), "--out", (d / "out").string()}, d / "again.txt");
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK(again.output.find("12 runs (7 run now, 5 resumed)") != std::string::npos);
  const auto after = read_csv(d / "out" / "runs.csv");
  REQUIRE(after.size() == 1 + 12);
  int marked = 0;
  for (const auto& r : after) marked += r[7] == "12345";
  CHECK(marked == 5);
  fs::remove_all(d);
}

TEST_CASE("a run past its time limit is recorded as timeout, with no metrics") {
  const fs::path d = fresh_dir("timeout");
  write(d / "long.toml", R"(# A leg of 20 km: minutes of mission time, far past a time limit of 0.2 s.
seeds = [7]
metrics = ["formation_error_m"]
max_mission_time_s = 100000
time_limit_s = 0.2

[scenario]
kind = "straight"
length_m = 20000
)");
  const Ran r = mlab({(d / "long.toml").string(), "--out", (d / "out").string()}, d / "out.txt");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto rows = read_csv(d / "out" / "runs.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows[1][0] == "all-s7");
  CHECK(rows[1][3] == "timeout");
  CHECK(rows[1][5] == "");
  fs::remove_all(d);
}

TEST_CASE("spec errors are given at their file, line and column, with exit status 1") {
  const fs::path d = fresh_dir("errors");
  const std::string spec = (d / "bad.toml").string();
  write(d / "bad.toml", R"(mission = "nowhere.cmdl"
seeds = [1, -2]
[factors]
formation = ["wedge", "triangle"]
speed = [1, 2]
)");
  const Ran r = mlab({spec, "--out", (d / "out").string()}, d / "out.txt");
  CHECK(r.status == 1);
  CHECK(r.output == spec + ":1:11: error: no mission script '" + (d / "nowhere.cmdl").string() + "'\n" +
                        "mission = \"nowhere.cmdl\"\n          ^\n" +
                        spec + ":4:23: error: unknown formation 'triangle' (line, column, diamond, wedge, ...)\n" +
                        "formation = [\"wedge\", \"triangle\"]\n                      ^\n" +
                        spec + ":5:9: error: unknown factor 'speed' (formation, reference, architecture, team_size, "
                               "operator, param.KEY)\n" +
                        "speed = [1, 2]\n        ^\n" +
                        spec + ":2:13: error: a seed must be a whole number >= 0\n" +
                        "seeds = [1, -2]\n            ^\n");
  write(d / "syntax.toml", "seeds = [1, 2\n");
  const Ran s = mlab({(d / "syntax.toml").string(), "--out", (d / "out").string()}, d / "syntax.txt");
  CHECK(s.status == 1);
  CHECK(s.output.rfind((d / "syntax.toml").string() + ":", 0) == 0);
  CHECK(!fs::exists(d / "out"));
  fs::remove_all(d);
}

TEST_CASE("mlab score of a run with robot processes gives the formation error its summary line prints") {
  // With robot processes the log holds the steps in the robots' perceptions, not on
  // their MISSION channels (those are in-process runs' only).
  const fs::path d = fresh_dir("processes");
  const std::string log = (d / "dogleg.lcmlog").string();
  cohort::test::ChildProcess run({MLAB_PATH, "run", std::string(COHORT_MISSIONS_DIR) + "/dogleg", "--quiet", "--log", log},
                                 (d / "run.txt").string());
  REQUIRE(run.wait(std::chrono::seconds(300)) == 0);
  const std::string summary = run.output();
  INFO(summary);
  const auto at = summary.find("formation error mean ");
  REQUIRE(at != std::string::npos);
  const double printed = std::stod(summary.substr(at + 21));
  cohort::test::ChildProcess score({MLAB_PATH, "score", log, "--csv"}, (d / "score.txt").string());
  REQUIRE(score.wait(std::chrono::seconds(60)) == 0);
  std::istringstream csv(score.output());
  std::vector<std::string> header, row;
  REQUIRE(read_csv_row(csv, &header));
  REQUIRE(read_csv_row(csv, &row));
  REQUIRE(header[1] == "formation_error_m");
  REQUIRE(row[0] == "run");
  // In process the scorer gives the simulator's own number to 1e-12 (the dogleg test
  // above). With robot processes it is short by about 0.1 % (13.486 against 13.50
  // here; the maximum and the ticks are the same): at the first tick the simulator
  // measures robots 2 and 3 with a step the log has only after that tick's state (2
  // of 17,315 samples, 43 and 108 m). Not fixed yet, so held to that, not hidden.
  CHECK(std::stod(row[1]) == Approx(printed).epsilon(0.002));
  fs::remove_all(d);
}
