#pragma once
/// A readable summary of a plan, as `mlab check` prints it.

#include "cohort/mlab/plan.hpp"

#include <string>

namespace cohort::mlab {

/// The plan in plain text, the same for the same plan on any machine: the mission,
/// scenario and overlay (with its measures counted by kind), the world settings, the
/// robot kinds with their parameters, the robots by id, the units as a tree, and each
/// step with its commands and their goals in world coordinates. Numbers are written in
/// their shortest exact form (50, 0.3, -10). Ends with '\n'.
std::string describe_plan(const Plan& plan);

}  // namespace cohort::mlab
