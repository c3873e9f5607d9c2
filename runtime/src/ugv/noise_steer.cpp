#include "cohort/runtime/ugv/noise_steer.hpp"

#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const NoiseSteerConfig& c, std::string* error) {
  ConfigCheck check("noise_steer", error);
  check.non_negative("weight", c.weight);
  check.non_negative("sigma_rad", c.sigma_rad);
  check.at_least("persistence_cycles", c.persistence_cycles, 1.0);
  return check.ok();
}

GaussianVote NoiseSteer::step(double max_steer_rad) {
  if (cycles_until_redraw_ == 0) {
    // Drawn as a fraction of the limit, so a change of limit keeps the sequence.
    fraction_ = rng_.uniform(-1.0, 1.0);
    const double p = config_.persistence_cycles >= 1.0 ? config_.persistence_cycles : 1.0;
    cycles_until_redraw_ = static_cast<std::uint64_t>(p);
  }
  --cycles_until_redraw_;
  const double limit = std::isfinite(max_steer_rad) ? std::max(max_steer_rad, 0.0) : 0.0;
  return GaussianVote{fraction_ * limit, 1.0, config_.sigma_rad, config_.weight};
}

GaussianVote NoiseSteer::step(TurnArbiter& arbiter) {
  const GaussianVote vote = step(arbiter.arcs().max_steer_rad());
  arbiter.vote(vote);
  return vote;
}

void NoiseSteer::reseed(std::uint64_t seed) {
  config_.seed = seed;
  rng_.reseed(seed);
  cycles_until_redraw_ = 0;
}

}  // namespace cohort::runtime::ugv
