#include "cohort/runtime/ugv/steering_arcs.hpp"

#include "cohort/runtime/config_check.hpp"

#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const SteeringArcsConfig& c, std::string* error, std::string_view owner) {
  ConfigCheck check(owner, error);
  if (c.arc_count < 2) check.fail("arc_count", c.arc_count, "must be >= 2");
  if (c.arc_count > static_cast<int>(kMaxArcs))
    check.fail("arc_count", c.arc_count, "must be <= " + std::to_string(kMaxArcs));
  check.positive("max_steer_rad", c.max_steer_rad);
  if (check.ok() && !(c.max_steer_rad < std::numbers::pi / 2.0))
    check.fail("max_steer_rad", c.max_steer_rad, "must be < pi/2 (1.5708)");
  return check.ok();
}

SteeringArcs::SteeringArcs() : SteeringArcs(SteeringArcsConfig{}) {}

SteeringArcs::SteeringArcs(const SteeringArcsConfig& config) {
  const SteeringArcsConfig c = validate(config, nullptr) ? config : SteeringArcsConfig{};
  count_ = static_cast<std::size_t>(c.arc_count);
  max_steer_rad_ = c.max_steer_rad;
  spacing_rad_ = 2.0 * max_steer_rad_ / static_cast<double>(count_ - 1);
  // max * (2k - (N-1)) / (N-1): the integer numerator is exactly antisymmetric, so
  // arcs k and N-1-k are exact negatives and mirrored votes tie exactly.
  const double n1 = static_cast<double>(count_ - 1);
  for (std::size_t k = 0; k < count_; ++k) {
    angles_[k] = max_steer_rad_ * (2.0 * static_cast<double>(k) - n1) / n1;
    tans_[k] = std::tan(angles_[k]);
  }
}

double SteeringArcs::clip(double angle_rad) const {
  if (std::isnan(angle_rad)) return 0.0;
  if (angle_rad > max_steer_rad_) return max_steer_rad_;
  if (angle_rad < -max_steer_rad_) return -max_steer_rad_;
  return angle_rad;
}

std::size_t SteeringArcs::nearest(double angle_rad) const {
  if (std::isnan(angle_rad)) return straight_index();
  // Position in arcs from the rightmost: 0 .. N-1. floor(x + 0.5) sends a half to
  // the higher (left) index.
  const double x = (clip(angle_rad) / spacing_rad_) + static_cast<double>(count_ - 1) / 2.0;
  const double k = std::floor(x + 0.5);
  if (k <= 0.0) return 0;
  if (k >= static_cast<double>(count_ - 1)) return count_ - 1;
  return static_cast<std::size_t>(k);
}

}  // namespace cohort::runtime::ugv
