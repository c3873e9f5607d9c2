#pragma once
/// noise-steer: the UGV form of the noise schema, a random steering vote held for a
/// number of cycles ("reactive grease" against local minima: two ways round an
/// obstacle that score alike, a box canyon). It casts no speed vote. Seeded, so runs
/// repeat.

#include "cohort/runtime/rng.hpp"
#include "cohort/runtime/ugv/votes.hpp"

#include <cstdint>
#include <string>

namespace cohort::runtime::ugv {

class TurnArbiter;

struct NoiseSteerConfig {
  double weight = 1.0;               ///< The behavior's vote weight, >= 0 (give it little: gain 0.1).
  double sigma_rad = 0.25;           ///< Spread of its Gaussian vote, >= 0.
  double persistence_cycles = 6.0;   ///< Cycles between new angles, >= 1 (rounded down).
  std::uint64_t seed = 1;
};

/// weight, sigma_rad >= 0 and persistence_cycles >= 1, finite. Messages name
/// "noise_steer.<param> = <value>".
bool validate(const NoiseSteerConfig& config, std::string* error);

class NoiseSteer {
 public:
  /// Precondition: validate(config) passed.
  explicit NoiseSteer(const NoiseSteerConfig& config) : config_(config), rng_(config.seed) {}

  /// One cycle: a Gaussian vote (value 1, the config's weight and sigma) centred on a
  /// steering angle drawn uniformly from [-max_steer_rad, max_steer_rad], redrawn on
  /// the first call and then every `persistence_cycles` calls.
  GaussianVote step(double max_steer_rad);
  /// The same, cast on the arbiter with its limit.
  GaussianVote step(TurnArbiter& arbiter);

  /// Starts the sequence again from `seed`.
  void reseed(std::uint64_t seed);
  NoiseSteerConfig& config() { return config_; }

 private:
  NoiseSteerConfig config_;
  Rng rng_;
  std::uint64_t cycles_until_redraw_ = 0;
  double fraction_ = 0.0;  // the angle drawn, as a fraction of the limit in [-1, 1]
};

}  // namespace cohort::runtime::ugv
