#pragma once
/// Carries an experiment out: each run one `mlab run` child process, up to `jobs` at
/// once, each scored from its log as it ends and its row appended to runs.csv; the runs
/// runs.csv already holds (an interrupted experiment's) are not run again. Then
/// summary.csv and the report (experiment_report.hpp).

#include "cohort/mlab/experiment/experiment_plan.hpp"
#include "cohort/mlab/experiment/experiment_results.hpp"
#include "cohort/mlab/experiment/experiment_spec.hpp"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace cohort::mlab {

struct ExperimentOptions {
  std::string out_dir;  ///< Created if missing.
  int jobs = 1;         ///< Runs at once, >= 1.
  RunPrograms programs;
};

/// How far an experiment has got, after each run that ends.
struct ExperimentProgress {
  std::size_t done = 0;     ///< Runs with a row (resumed ones included).
  std::size_t total = 0;
  std::size_t resumed = 0;  ///< Rows found in runs.csv at the start.
  std::size_t not_completed = 0;  ///< Rows whose status is not completed.
  double elapsed_s = 0.0;   ///< Wall time since this invocation started.
  double eta_s = -1.0;      ///< Wall time left at the pace so far; -1 before any run ended.
};

/// What the experiment ended with.
struct ExperimentOutcome {
  std::vector<ExperimentCell> cells;
  std::vector<RunRow> rows;  ///< Every run with a row, in the plan's order.
  std::size_t ran = 0, resumed = 0;
  bool interrupted = false;  ///< `stop` was set: the missing runs are left for a resume.
  double wall_s = 0.0;
};

/// Runs what is missing of `spec` into `options.out_dir`. `progress` is called after
/// each run ends (and once at the start). False (with `error`) when the directory,
/// runs.csv or a run's files cannot be written, or runs.csv is another experiment's.
bool run_experiment(const ExperimentSpec& spec, const ExperimentOptions& options, const std::atomic<bool>& stop,
                    const std::function<void(const ExperimentProgress&)>& progress, ExperimentOutcome* outcome,
                    std::string* error);

}  // namespace cohort::mlab
