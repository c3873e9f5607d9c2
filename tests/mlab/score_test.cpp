// `mlab score`'s metrics from a run's log: the formation error the scorer measures
// from the logged world states and mission steps is the simulator's own, the one the
// run's summary line prints.

#include "cohort/mlab/experiment/csv.hpp"
#include "cohort/mlab/experiment/metrics.hpp"
#include "cohort/mlab/experiment/run_trace.hpp"
#include "cohort/mlab/experiment/score_table.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/run/sim_run.hpp"
#include "cohort/support/diagnostic.hpp"
#include "scouts.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace cohort;

namespace {

// missions/dogleg in process, seed 1, logged to `log`, as `mlab run --inproc --log` runs it.
mlab::RunResult run_logged(const std::string& mission, const std::string& log) {
  support::Diagnostics diags;
  mlab::Plan plan;
  REQUIRE(mlab::load_plan(mission, &plan, diags));
  mlab::SimRunOptions options;
  options.inproc = true;
  options.quiet = true;
  options.default_controller = &generated::scout::make_controller;
  options.kinds.assign(plan.kinds.size(), mlab::ResolvedKind{"", true});
  options.log_path = log;
  const std::atomic<bool> stop{false};
  std::ostringstream out, err;
  mlab::RunResult result;
  std::string error;
  const bool ran = mlab::run_in_simulator(plan, options, stop, out, err, &result, &error);
  INFO(error << err.str());
  REQUIRE(ran);
  return result;
}

double metric(const char* name, const mlab::RunTrace& trace) {
  const mlab::Metric* m = mlab::find_metric(name);
  REQUIRE(m != nullptr);
  return m->run(trace);
}

std::string temp_log(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("cohort_score_") + std::to_string(getpid()) + name))
      .string();
}

}  // namespace

TEST_CASE("the scorer's formation error of a logged dogleg run is the one its summary prints") {
  const std::string log = temp_log("_dogleg.lcmlog");
  const mlab::RunResult result = run_logged(std::string(COHORT_MISSIONS_DIR) + "/dogleg", log);
  REQUIRE(result.formation_samples > 0);
  mlab::RunTrace trace;
  std::string error;
  REQUIRE(mlab::trace_log(log, &trace, &error));
  std::filesystem::remove(log);
  std::uint64_t samples = 0;
  for (const auto& r : trace.robots) samples += r.formation_samples;
  CHECK(samples == result.formation_samples);
  CHECK(metric("formation_error_m", trace) == Approx(result.mean_formation_error_m).epsilon(1e-12));
  CHECK(metric("formation_error_max_m", trace) == result.max_formation_error_m);
  CHECK(metric("out_of_formation_pct", trace) == Approx(100.0 * result.out_of_formation_share).epsilon(1e-12));
  CHECK(metric("completed", trace) == 1.0);
  CHECK(metric("time_to_complete_s", trace) == Approx(result.mission_time_s));
  CHECK(metric("steps_done", trace) == static_cast<double>(result.steps_done));
  CHECK(metric("obstacle_collisions", trace) == static_cast<double>(result.obstacle_collisions));
  CHECK(metric("robot_collisions", trace) == static_cast<double>(result.robot_collisions));
  CHECK(trace.states == result.ticks);
  // Every robot went somewhere, and not in a straight line (the dogleg turns).
  for (const auto& r : trace.robots) {
    const double ratio = mlab::find_metric("path_ratio")->robot(trace, r);
    CHECK(ratio > 1.0);
    CHECK(ratio < 3.0);
  }
}

TEST_CASE("every metric has a name, a unit and a definition, and the per-robot ones a robot function") {
  for (const auto& m : mlab::all_metrics()) {
    INFO(m.name);
    CHECK(!m.name.empty());
    CHECK(!m.unit.empty());
    CHECK(!m.definition.empty());
    CHECK(m.run != nullptr);
    CHECK((m.robot != nullptr) == (m.scope == mlab::MetricScope::per_robot));
    CHECK(mlab::find_metric(m.name) == &m);
  }
  CHECK(mlab::find_metric("no_such_metric") == nullptr);
}

TEST_CASE("a log that is no run's is refused with the file's name") {
  mlab::RunTrace trace;
  std::string error;
  CHECK_FALSE(mlab::trace_log("/nonexistent/run.lcmlog", &trace, &error));
  CHECK(error == "/nonexistent/run.lcmlog: no such log file");
}

TEST_CASE("CSV rows read back as written, quotes, commas and line breaks included") {
  std::stringstream s;
  const std::vector<std::string> row{"plain", "a,b", "say \"hi\"", "two\nlines", ""};
  mlab::write_csv_row(row, s);
  mlab::write_csv_row({"1.5", "", "x"}, s);
  CHECK(s.str() == "plain,\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\",\n1.5,,x\n");
  std::vector<std::string> back;
  REQUIRE(mlab::read_csv_row(s, &back));
  CHECK(back == row);
  REQUIRE(mlab::read_csv_row(s, &back));
  CHECK(back == std::vector<std::string>{"1.5", "", "x"});
  CHECK_FALSE(mlab::read_csv_row(s, &back));
  CHECK(mlab::csv_number(0.1) == "0.1");
  CHECK(mlab::csv_number(std::nan("")) == "");
  CHECK(std::isnan(mlab::csv_value("")));
  CHECK(mlab::csv_value("2.25") == 2.25);
}
