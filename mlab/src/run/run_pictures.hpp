#pragma once
// Private: the pictures a run ends with (--picture, --svg).

#include "cohort/mlab/plan.hpp"
#include "cohort/render/run_record.hpp"

#include <ostream>
#include <string>

namespace cohort::mlab {

/// Draws `record` to `png` and `svg` (each "" for none), titled with the mission's
/// name (or the overlay's scenario); a picture that cannot be written is said on `err`.
void write_pictures(const Plan& plan, const render::RunRecord& record, const std::string& png, const std::string& svg,
                    std::ostream& err);

}  // namespace cohort::mlab
