#pragma once
/// The description of a run that opens its log (COHORT/MLAB/RUN): enough for
/// `mlab replay` to draw the run from the log alone, and for `mlab watch` to show it.

#include "cohort/lcmt_run_info.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/odl/overlay.hpp"
#include "cohort/render/world_state.hpp"

#include <cstdint>
#include <string>

namespace cohort::mlab {

/// How the simulator measures the formations (lcmt_run_info's formation_spacing_m,
/// formation_slop_m, arrival_radius_m); all 0 for a run without one.
struct RunMeasure {
  double formation_spacing_m = 0.0;
  double formation_slop_m = 0.0;
  double arrival_radius_m = 0.0;
};

/// The plan's names and paths, the robots in `world` and its circular obstacles, and
/// how the run's formations are measured.
lcmt_run_info make_run_info(const Plan& plan, const render::WorldState& world, bool solid_boundaries,
                            const RunMeasure& measure, std::int64_t utime);

/// The overlay and static world a run description names.
struct RunInfoWorld {
  std::string overlay_path;   ///< The one read (or tried).
  bool overlay_read = false;  ///< False when there is none or it cannot be read.
  odl::Overlay overlay;       ///< Empty unless read.
  render::WorldState world;   ///< The overlay's static scene (walls as the run had them) and the run's obstacles.
};

/// Reads the overlay at `overlay_path` (the one `info` names when "") and builds its
/// scene with `info`'s obstacles (those with a finite centre and a positive radius).
/// Without a readable overlay the world holds the obstacles alone.
RunInfoWorld world_of_run_info(const lcmt_run_info& info, const std::string& overlay_path);

}  // namespace cohort::mlab
