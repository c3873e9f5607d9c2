#pragma once
/// A scored run written out (`mlab score`): every metric of metrics.hpp for the run
/// and for each of its robots.

#include "cohort/mlab/experiment/run_trace.hpp"

#include <ostream>

namespace cohort::mlab {

/// A table for people: a line a metric, its unit, the run's value and each robot's
/// (to three decimals; "-" where there is none).
void write_score_table(const RunTrace& trace, std::ostream& out);

/// CSV: a header `robot,<metric>...`, then the row `run` and a row a robot (its name);
/// numbers written exactly (support::shortest_number), empty where there is none.
void write_score_csv(const RunTrace& trace, std::ostream& out);

}  // namespace cohort::mlab
