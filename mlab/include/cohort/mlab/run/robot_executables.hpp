#pragma once
/// Which program runs each kind of robot a script declares. `ROBOT`, and the
/// original's "mlab-2.0-robot" and "robot", are Cohort's default robot (the scouts);
/// `--robot NAME=EXECUTABLE` maps a NEW-ROBOT by its name (or by the executable it
/// names); anything else is a path, relative to the script's folder, `~` expanded.

#include "cohort/mlab/plan.hpp"

#include <string>
#include <utility>
#include <vector>

namespace cohort::mlab {

struct ExecutableOptions {
  std::string default_robot;  ///< The scouts executable's path.
  /// --robot NAME=EXECUTABLE, in the order given.
  std::vector<std::pair<std::string, std::string>> mappings;
};

struct ResolvedKind {
  std::string executable;   ///< A path that exists and is executable.
  bool default_robot = false;
};

/// One entry per Plan::kinds. Appends to `notes` what the user should know (a host
/// that is not this machine: the robot runs here). False, with every kind that has
/// no program here named in `error` (and how to map it), when one cannot be found.
bool resolve_executables(const Plan& plan, const ExecutableOptions& options, std::vector<ResolvedKind>* out,
                         std::vector<std::string>* notes, std::string* error);

/// True for the names of the default robot: "ROBOT", "mlab-2.0-robot", "robot".
bool is_default_robot_name(std::string_view executable);

}  // namespace cohort::mlab
