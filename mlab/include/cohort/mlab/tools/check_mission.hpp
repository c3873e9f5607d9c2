#pragma once
/// `mlab check mission.cmdl [--operator FILE]`: parses a CMDL script and its overlay,
/// and prints the plan; with an operator script, checks it against the plan too.

#include <iosfwd>
#include <string>
#include <vector>

namespace cohort::mlab::tools {

/// Exit status of `check_mission`.
inline constexpr int kCheckOk = 0;          ///< The script is valid (warnings allowed).
inline constexpr int kCheckErrors = 1;      ///< It (or its overlay) has errors.
inline constexpr int kCheckUnreadable = 2;  ///< The script (or the operator script) cannot be read.

struct CheckOptions {
  std::string operator_path;     ///< An operator script to check against the plan; "" none.
  std::string personality_path;  ///< Its personality file; "" personality_file beside the mission, if any.
  /// The robots' parameter keys, when known (the default robot's); empty: not checked.
  std::vector<std::string> parameter_keys;
  /// The traits those robots declare (with parameter_keys).
  std::vector<std::string> robot_traits;
};

/// Loads the script at `path` and its plan (load_plan). Valid: writes the warnings, if
/// any, and a summary line ("0 errors, 3 warnings") to `err`, `describe_plan` to `out`,
/// and returns 0. With errors: writes every rendered diagnostic (file:line:col, the
/// line and a caret) and the summary line to `err`, and returns 1. Unreadable: writes
/// "<path>: error: cannot read '<path>': <reason>" to `err` and returns 2.
/// With `options.operator_path`, the operator script is read and checked against the
/// plan and the personality in the same way (its diagnostics after the mission's, one
/// summary line for both), and its actions are listed after the plan, by time.
int check_mission(const std::string& path, std::ostream& out, std::ostream& err, const CheckOptions& options = {});

}  // namespace cohort::mlab::tools
