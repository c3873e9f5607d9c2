#pragma once
/// A scripted operator (`mlab run --operator FILE`), for tests, benchmarks and
/// experiments: one action per line at a mission time in seconds, `#` comments.
///
///   at 120   joystick 0.0 -1.0       # east, north components, magnitude <= 1
///   at 300   joystick off
///   at 10    personality Aggressiveness 0.9
///
/// Lines may come in any order; the script runs them by time, lines of the same
/// time in the order written.

#include "cohort/mlab/operator/operator_action.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab {

/// One line of a script.
struct OperatorScriptLine {
  double time_s = 0.0;    ///< Mission time at which the action is given, >= 0.
  OperatorAction action;  ///< Its origin is "<file>:<line>".
  int line = 1;
  /// The 1-based column of each of the action's words (the first is the verb's),
  /// for diagnostics about a field.
  std::vector<int> word_columns;
};

struct OperatorScript {
  std::string file;                     ///< As given.
  std::vector<OperatorScriptLine> lines;  ///< By time; the same time in file order.
};

/// Parses a script's `text`, named `file` in diagnostics (file:line:col, the line and
/// a caret). Reads every line, reporting each line's first error; false when any
/// line has one. `*out` holds the lines that parsed.
bool parse_operator_script(std::string_view text, std::string_view file, OperatorScript* out,
                           support::Diagnostics& diags);

/// Reads the file at `path` and parses it. False when it has errors or cannot be
/// read (a cannot_read_script error at `path:1:1`, and `*unreadable` set when given).
bool load_operator_script(const std::string& path, OperatorScript* out, support::Diagnostics& diags,
                          bool* unreadable = nullptr);

}  // namespace cohort::mlab
