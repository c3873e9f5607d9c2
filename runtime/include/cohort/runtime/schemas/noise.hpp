#pragma once
/// noise: the AuRA background schema, a random unit vector held for a number of
/// cycles ("reactive grease" against local minima). Seeded, so runs repeat.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/rng.hpp"

#include <cstdint>
#include <string>

namespace cohort::runtime {

struct NoiseConfig {
  double persistence_cycles = 20.0;  ///< Cycles between new directions (library default; Balch's robot: 6).
  std::uint64_t seed = 1;
};

/// persistence_cycles >= 1 (it is rounded down to whole cycles).
bool validate(const NoiseConfig& config, std::string* error);

class Noise {
 public:
  /// Precondition: validate(config) passed.
  explicit Noise(const NoiseConfig& config) : config_(config), rng_(config.seed) {}

  /// One cycle: a unit vector in a world-frame direction drawn uniformly, redrawn on
  /// the first call and then every `persistence_cycles` calls.
  Vec2 step();

  /// Starts the sequence again from `seed`.
  void reseed(std::uint64_t seed);
  NoiseConfig& config() { return config_; }

 private:
  NoiseConfig config_;
  Rng rng_;
  std::uint64_t cycles_until_redraw_ = 0;
  Vec2 current_ = Vec2::Zero();
};

}  // namespace cohort::runtime
