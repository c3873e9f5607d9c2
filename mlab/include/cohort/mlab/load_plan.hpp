#pragma once
/// A CMDL mission file in, its plan out: read, parse, resolve. What `mlab check` and
/// `mlab run` start with.

#include "cohort/mlab/make_plan.hpp"
#include "cohort/mlab/plan.hpp"

#include <string>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab {

/// Reads and parses the script at `path` (cmdl::load_script), then resolves it
/// (make_plan) when its syntax has no error: names are not checked in a script whose
/// statements could not all be read. False when the script or its plan has errors;
/// `*unreadable`, when given, is set when the script itself cannot be read (an error
/// at `path:1:1` naming the path and the reason). `*out` is reset first.
bool load_plan(const std::string& path, Plan* out, support::Diagnostics& diags, bool* unreadable = nullptr,
               const PlanOptions& options = {});

}  // namespace cohort::mlab
