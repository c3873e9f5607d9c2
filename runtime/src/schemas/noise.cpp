#include "cohort/runtime/schemas/noise.hpp"

#include "cohort/runtime/config_check.hpp"

namespace cohort::runtime {

bool validate(const NoiseConfig& c, std::string* error) {
  ConfigCheck check("noise", error);
  check.at_least("persistence_cycles", c.persistence_cycles, 1.0);
  return check.ok();
}

Vec2 Noise::step() {
  if (cycles_until_redraw_ == 0) {
    current_ = unit_vector(rng_.uniform(0.0, 2.0 * kPi));
    const double p = config_.persistence_cycles >= 1.0 ? config_.persistence_cycles : 1.0;
    cycles_until_redraw_ = static_cast<std::uint64_t>(p);
  }
  --cycles_until_redraw_;
  return current_;
}

void Noise::reseed(std::uint64_t seed) {
  config_.seed = seed;
  rng_.reseed(seed);
  cycles_until_redraw_ = 0;
}

}  // namespace cohort::runtime
