#pragma once
/// A progress event as mlab prints it and logs it.

#include "cohort/lcmt_mission_progress.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/progress.hpp"

#include <string>

namespace cohort::mlab {

/// "mlab: step 2a done     t=84.3 s  wall 0.31 s  4/4 robots arrived".
std::string progress_line(const ProgressEvent& event, double wall_s);

/// The event as the COHORT/MLAB/PROGRESS message, with `line` as its text.
lcmt_mission_progress progress_message(const ProgressEvent& event, const std::string& line, std::int64_t utime);

}  // namespace cohort::mlab
