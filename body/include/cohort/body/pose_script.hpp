#pragma once
/// Pose scripts for the scripted test body: where the robot is at given times.

#include "cohort/runtime/geometry.hpp"
#include "cohort/support/diagnostic.hpp"

#include <string_view>
#include <vector>

namespace cohort::body {

/// Where the script puts the robot at a time.
struct ScriptWaypoint {
  double time_s = 0.0;       ///< Body time, s.
  runtime::Pose2 pose;       ///< World frame.
};

/// Reads a pose script: one waypoint a line, `at TIME_S X_M Y_M [HEADING_DEG]`, `#`
/// comments, blank lines; times must increase. False with diagnostics (file:line:col)
/// for anything else. `file` names the text in the diagnostics.
bool parse_pose_script(std::string_view file, std::string_view text, std::vector<ScriptWaypoint>* out,
                       support::Diagnostics& diagnostics);

}  // namespace cohort::body
