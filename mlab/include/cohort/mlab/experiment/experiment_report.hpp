#pragma once
/// An experiment's report: DIR/report.md with the summary table of each metric, the
/// charts (plots/<metric>-bars and -box, PNG and SVG) and the path of one run a cell
/// (paths/<cell>, drawn from its log as `mlab replay` draws it).

#include "cohort/mlab/experiment/experiment_results.hpp"
#include "cohort/mlab/experiment/experiment_runner.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace cohort::mlab {

/// Writes report.md, the charts and the paths into `out_dir`; false with `error`
/// when a file cannot be written.
bool write_report(const ExperimentSpec& spec, const ExperimentOutcome& outcome, const std::vector<CellSummary>& summary,
                  const std::string& out_dir, std::string* error);

/// `mlab experiment --compare`: cells `a` and `b` of the runs.csv at `runs_csv` on
/// `metric`: each cell's n, mean and sd, Welch's t test and the Mann-Whitney U test.
/// False (with `error`) when the file, a cell or the metric is not there.
bool compare_cells(const std::string& runs_csv, const std::string& a, const std::string& b, const std::string& metric,
                   std::ostream& out, std::string* error);

}  // namespace cohort::mlab
