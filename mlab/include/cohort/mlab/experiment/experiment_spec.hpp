#pragma once
/// An experiment's spec (a TOML file, docs/experiments.md): what to run (a mission, or
/// a generated scenario), the factors crossed into cells, the seeds, the metrics and
/// the limits of each run.

#include <string>
#include <utility>
#include <vector>

namespace cohort::mlab {

/// A generated scenario: a straight leg, a turn, or a straight leg across a random
/// obstacle field (experiment_scenario.hpp writes its CMDL script and ODL overlay).
struct ScenarioSpec {
  enum class Kind { straight, turn, obstacle_field };
  Kind kind = Kind::straight;
  double length_m = 400.0;          ///< Each leg's length.
  double turn_deg = 90.0;           ///< turn: the heading change at the end of the first leg, + left.
  double coverage_percent = 10.0;   ///< obstacle_field: the share of the area in obstacles.
  double min_radius_m = 2.0, max_radius_m = 5.0;  ///< obstacle_field: the obstacles' radii.
};

/// One factor: its name (formation, reference, architecture, team_size, operator or
/// param.KEY) and its levels, as text.
struct ExperimentFactor {
  std::string name;
  std::vector<std::string> levels;
};

struct ExperimentSpec {
  std::string path;                 ///< The spec file, as given.
  std::string name;                 ///< `name`; the file's stem when absent.
  std::string mission;              ///< `mission`: a CMDL script (absolute), or "" for the scenario.
  bool has_scenario = false;
  ScenarioSpec scenario;
  std::vector<ExperimentFactor> factors;  ///< In the spec's order; crossed, the first varying slowest.
  std::vector<long long> seeds;           ///< Each cell runs once with each.
  std::vector<std::string> metrics;       ///< Metric names (metrics.hpp); every metric when absent.
  double max_mission_time_s = 1500.0;     ///< `max_mission_time_s`: mlab run --max-time.
  double time_limit_s = 600.0;            ///< `time_limit_s`: wall seconds after which a run is killed.
};

/// Reads and checks the spec at `path`. False with `error` set to every problem found
/// as "file:line:col: error: message", the line and a caret; `unreadable` set when the
/// file cannot be read at all.
bool read_experiment_spec(const std::string& path, ExperimentSpec* spec, std::string* error, bool* unreadable);

}  // namespace cohort::mlab
