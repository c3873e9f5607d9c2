#pragma once
/// The metrics of a run, after Balch and Arkin's formation papers: one table, one row
/// a metric (its name, unit, whether it is also taken per robot, its definition and the
/// functions that compute it from a RunTrace). A new metric is one row added to the
/// table in metrics.cpp; `mlab score`, `mlab experiment` and docs/experiments.md take
/// every row. A value that does not exist for a run (the time to complete a mission
/// that did not complete) is NaN, written as an empty cell.

#include "cohort/mlab/experiment/run_trace.hpp"

#include <span>
#include <string_view>

namespace cohort::mlab {

/// Whether a metric is a value of the whole run only, or also one of each robot.
enum class MetricScope { per_run, per_robot };

struct Metric {
  std::string_view name;        ///< As in the CSV columns and the spec's `metrics` list.
  std::string_view unit;        ///< "m", "%", "s", "count", "ratio", "bool".
  MetricScope scope = MetricScope::per_run;
  std::string_view definition;  ///< One sentence, for `mlab score --list`.
  /// The run's value; NaN when the run has none.
  double (*run)(const RunTrace& trace) = nullptr;
  /// One robot's value (per_robot metrics only; null otherwise); NaN when it has none.
  double (*robot)(const RunTrace& trace, const RobotTrace& robot) = nullptr;
};

/// Every metric, in the order of the CSV columns.
std::span<const Metric> all_metrics();

/// The metric named `name`; null when there is none.
const Metric* find_metric(std::string_view name);

}  // namespace cohort::mlab
