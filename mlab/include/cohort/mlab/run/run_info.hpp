#pragma once
/// The description of a run that opens its log (COHORT/MLAB/RUN): enough for
/// `mlab replay` to draw the run from the log alone.

#include "cohort/lcmt_run_info.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/render/world_state.hpp"

#include <cstdint>

namespace cohort::mlab {

/// The plan's names and paths, the robots in `world` and its circular obstacles.
lcmt_run_info make_run_info(const Plan& plan, const render::WorldState& world, bool solid_boundaries, std::int64_t utime);

}  // namespace cohort::mlab
