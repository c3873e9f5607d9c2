#pragma once
/// The two kinds of steering vote a UGV behavior hands the turn arbiter: a Gaussian
/// spread about one angle, or one value per arc. Plain values, so a behavior can be
/// a pure function and the caller (or a generated controller) casts the vote.

#include "cohort/runtime/ugv/steering_arcs.hpp"

#include <array>
#include <cstddef>
#include <span>

namespace cohort::runtime::ugv {

/// Adds weight * value * exp(-(a_k - centre)^2 / (2 sigma^2)) to every arc k.
struct GaussianVote {
  double centre_rad = 0.0;  ///< Egocentric steering angle, + left. Not wrapped (steering is not periodic).
  double value = 1.0;       ///< In [-1, 1]; clipped by the arbiter.
  double sigma_rad = 0.1;   ///< Spread; <= 0 puts the whole vote on the nearest arc.
  double weight = 1.0;      ///< The behavior's weight, >= 0.
};

/// One vote per arc, index k for SteeringArcs::angle_rad(k).
struct ArcVotes {
  std::array<double, kMaxArcs> values{};  ///< Each in [-1, 1]; clipped by the arbiter.
  std::size_t count = 0;                  ///< Must equal the arbiter's arc count.
  double weight = 1.0;                    ///< The behavior's weight, >= 0.

  std::span<const double> view() const { return {values.data(), count}; }
};

}  // namespace cohort::runtime::ugv
