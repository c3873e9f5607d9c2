#pragma once
/// From a parsed CMDL script to the plan mlab carries out: the overlay loaded (relative
/// to the script's folder) with the script's own control measures added, the robots
/// numbered, the units built, every command's point found in the overlay, and every
/// name and number checked. What parses but mlab does not carry out is reported as a
/// warning that names it; docs/cmdl.md lists them.

#include "cohort/mlab/cmdl/script.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/support/read_file.hpp"

#include <functional>
#include <string>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab {

/// How make_plan reaches files.
struct PlanOptions {
  /// Reads the file at `path` into `*text`; false with the reason in `*error`. The disk
  /// by default; tests and the fuzzer serve overlays from memory.
  std::function<bool(const std::string& path, std::string* text, std::string* error)> read_file = support::read_file;
  /// The plan is for a run with an operator (docs/operator.md): the commands that wait
  /// for the operator (TELOP) are kept. Without one they are left out, with a warning.
  bool with_operator = false;
};

/// Resolves `script` into `*out`, reporting into `diags` at the script's (and the
/// overlay's) file:line:col: unknown units, points, robot kinds and formations, a
/// unit declared twice, a unit used as a robot, an overlay that cannot be read (at
/// the OVERLAY line, naming the path), numbers out of range, commands for robots
/// not yet placed by a START, robots never placed, two commands for one robot in a
/// step. `*out` is reset first and holds what could be resolved even when the
/// result is false. Commands mlab does not carry out (TELOP without an operator, a
/// second START for a unit already placed) are left out of their step, with a
/// warning; the step stays.
/// Returns true when nothing was an error (warnings allowed); the overlay's own
/// errors count. Precondition: `out` is not null.
bool make_plan(const cmdl::Script& script, const PlanOptions& options, Plan* out, support::Diagnostics& diags);

}  // namespace cohort::mlab
