#pragma once
/// An experiment's results on disk: runs.csv (a row a run, appended as each ends, so
/// an interrupted experiment keeps what it finished) and summary.csv (a row a cell and
/// metric: n, mean, standard deviation and the 95% confidence interval).

#include "cohort/mlab/experiment/experiment_plan.hpp"
#include "cohort/mlab/experiment/experiment_spec.hpp"

#include <map>
#include <string>
#include <vector>

namespace cohort::mlab {

/// How a run ended: the mission completed; it ran but did not complete (the mission
/// failed or its mission time ran out); the run passed the spec's wall time limit and
/// was killed; mlab crashed, refused the mission, or left no log that scores.
enum class RunStatus { completed, failed, timeout, crashed };
const char* to_string(RunStatus status);

/// One row of runs.csv.
struct RunRow {
  std::string id, cell;
  std::vector<std::string> levels;  ///< One per factor.
  long long seed = 0;
  RunStatus status = RunStatus::crashed;
  double wall_s = 0.0;
  std::vector<double> metrics;      ///< One per spec metric; NaN for none.
};

/// runs.csv's header: run, cell, each factor, seed, status, wall_s, each metric.
std::vector<std::string> runs_header(const ExperimentSpec& spec);

/// A row's cells in runs_header's order.
std::vector<std::string> run_cells(const RunRow& row);

/// Reads runs.csv at `path` into rows by run id; true with none when there is no file.
/// False (with `error`) when its header is not `header` (another experiment's) or a row
/// is not one of its rows.
bool read_runs(const std::string& path, const std::vector<std::string>& header, const ExperimentSpec& spec,
               std::map<std::string, RunRow>* rows, std::string* error);

/// A cell's summary of one metric, over the runs with a value for it.
struct CellSummary {
  std::string cell;
  std::string metric;
  std::size_t runs = 0;  ///< Runs of the cell (with or without the value).
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0, ci95_low = 0.0, ci95_high = 0.0;
};

/// Each cell's summary of each metric of the spec, cells in order, then metrics.
std::vector<CellSummary> summarize_cells(const ExperimentSpec& spec, const std::vector<ExperimentCell>& cells,
                                         const std::vector<RunRow>& rows);

/// Writes summary.csv: cell, each factor, metric, runs, n, mean, sd, ci95_low, ci95_high.
bool write_summary(const std::string& path, const ExperimentSpec& spec, const std::vector<ExperimentCell>& cells,
                   const std::vector<CellSummary>& summary, std::string* error);

}  // namespace cohort::mlab
