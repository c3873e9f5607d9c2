#include "cohort/runtime/aura/cooperative.hpp"

#include "cohort/runtime/config_check.hpp"

namespace cohort::runtime {

bool validate(const DriveLimits& l, std::string* error) {
  ConfigCheck check("drive", error);
  check.positive("base_speed_mps", l.base_speed_mps);
  check.positive("max_speed_mps", l.max_speed_mps);
  return check.ok();
}

Vec2 CooperativeSum::velocity(const DriveLimits& limits) const {
  // Clip the sum before scaling: an "infinite" repulsion (1e5) times the base speed
  // stays finite either way, but clipping first keeps the direction exact.
  const double max_sum = limits.max_speed_mps / limits.base_speed_mps;
  return clip_length(sum_, max_sum) * limits.base_speed_mps;
}

}  // namespace cohort::runtime
