#pragma once
/// `mlab check mission.cmdl`: parses a CMDL script and its overlay, and prints the plan.

#include <iosfwd>
#include <string>

namespace cohort::mlab::tools {

/// Exit status of `check_mission`.
inline constexpr int kCheckOk = 0;          ///< The script is valid (warnings allowed).
inline constexpr int kCheckErrors = 1;      ///< It (or its overlay) has errors.
inline constexpr int kCheckUnreadable = 2;  ///< The script cannot be read.

/// Loads the script at `path` and its plan (load_plan). Valid: writes the warnings, if
/// any, and a summary line ("0 errors, 3 warnings") to `err`, `describe_plan` to `out`,
/// and returns 0. With errors: writes every rendered diagnostic (file:line:col, the
/// line and a caret) and the summary line to `err`, and returns 1. Unreadable: writes
/// "<path>: error: cannot read '<path>': <reason>" to `err` and returns 2.
int check_mission(const std::string& path, std::ostream& out, std::ostream& err);

}  // namespace cohort::mlab::tools
