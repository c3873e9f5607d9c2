#include "cohort/sim/sensors/gaussian.hpp"

#include <cmath>

namespace cohort::sim {

runtime::Vec2 standard_normal_pair(runtime::Rng& rng) {
  // 1 - u keeps the logarithm's argument away from 0: u1 is in [2^-53, 1].
  const double u1 = 1.0 - rng.uniform();
  const double u2 = rng.uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * runtime::kPi * u2;
  return {r * std::cos(angle), r * std::sin(angle)};
}

double standard_normal(runtime::Rng& rng) { return standard_normal_pair(rng).x(); }

}  // namespace cohort::sim
