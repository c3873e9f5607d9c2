#pragma once
/// An experiment spec laid out as runs: its cells (one combination of the factors'
/// levels each), one run a cell and seed, and the `mlab run` command line of each, with
/// the generated scenario's script and overlay written where the runs find them.

#include "cohort/mlab/experiment/experiment_spec.hpp"

#include <string>
#include <vector>

namespace cohort::mlab {

/// One combination of the factors' levels.
struct ExperimentCell {
  std::string name;                 ///< The levels joined by '-' ("wedge-leader"); "all" with no factor.
  std::vector<std::string> levels;  ///< One per factor of the spec, in its order.
};

/// One run: a cell with a seed.
struct ExperimentRun {
  std::string id;  ///< "<cell>-s<seed>": its directory under runs/ and its key in runs.csv.
  std::size_t cell = 0;
  long long seed = 1;
};

/// The cells, the first factor varying slowest.
std::vector<ExperimentCell> experiment_cells(const ExperimentSpec& spec);

/// Every run: each cell with each seed, in that order.
std::vector<ExperimentRun> experiment_runs(const ExperimentSpec& spec, const std::vector<ExperimentCell>& cells);

/// Where the executables a run needs are.
struct RunPrograms {
  std::string mlab;       ///< The mlab executable (the running one, /proc/self/exe).
  std::string ugv_robot;  ///< architecture UGV: the robot executable (hummer_platoon).
};

/// Writes the run's mission (a generated scenario's script and overlay, under
/// `out_dir`/scenarios) if it has to, and gives the arguments after `mlab` that carry
/// it out, logging to `out_dir`/runs/<id>/run.lcmlog. False with `error` when a file
/// cannot be written.
bool prepare_run(const ExperimentSpec& spec, const ExperimentCell& cell, const ExperimentRun& run,
                 const std::string& out_dir, const RunPrograms& programs, std::vector<std::string>* arguments,
                 std::string* error);

}  // namespace cohort::mlab
