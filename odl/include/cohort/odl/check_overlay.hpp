#pragma once
/// `simserver --check world.ovl`: parses an overlay and prints what it holds.

#include <iosfwd>
#include <string>

namespace cohort::odl {

/// Exit status of `check_overlay`.
inline constexpr int kCheckOk = 0;          ///< The overlay is valid (warnings allowed).
inline constexpr int kCheckErrors = 1;      ///< It has errors.
inline constexpr int kCheckUnreadable = 2;  ///< The file cannot be read.

/// Loads the overlay at `path`. Valid: writes `odl::describe` of it to `out` and any
/// warnings to `err`, returns 0. With errors: writes every rendered diagnostic to
/// `err` (file:line:col, the line and a caret) and returns 1. Unreadable: writes
/// "<path>: error: cannot read '<path>': <reason>" to `err` and returns 2.
int check_overlay(const std::string& path, std::ostream& out, std::ostream& err);

}  // namespace cohort::odl
