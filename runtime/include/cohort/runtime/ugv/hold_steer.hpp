#pragma once
/// hold-steer: the UGV behavior that votes, weakly, for the steering angle the
/// vehicle already has, so the turn arbiter keeps a turn it has started instead of
/// dithering left and right when two ways round an obstacle score alike (DAMN ran a
/// similar turn-smoothing behavior).

#include "cohort/runtime/ugv/votes.hpp"

#include <string>

namespace cohort::runtime::ugv {

class TurnArbiter;

struct HoldSteerConfig {
  double weight = 0.3;     ///< The behavior's vote weight, >= 0; small next to goal (1) and avoidance (2).
  double sigma_rad = 0.1;  ///< Spread of its Gaussian vote (about 5.7 degrees), >= 0.
};

/// weight and sigma_rad finite and >= 0. Messages name "hold_steer.<param> = <value>".
bool validate(const HoldSteerConfig& config, std::string* error);

struct HoldSteerResult {
  double steer_rad = 0.0;    ///< The current angle, clipped to +-max_steer; + left.
  bool input_valid = true;   ///< False for a non-finite angle: steer 0, vote weight 0.
  GaussianVote vote;         ///< Centre steer_rad, value 1, the config's weight and sigma.
};

/// `current_steer_rad`: the front-wheel angle now (Perception::steer_rad, or the
/// previous cycle's decision). Pure.
HoldSteerResult hold_steer(const HoldSteerConfig& config, double current_steer_rad, double max_steer_rad);

/// The same with the arbiter's limit, and casts the vote (not when invalid).
HoldSteerResult hold_steer(const HoldSteerConfig& config, double current_steer_rad, TurnArbiter& arbiter);

}  // namespace cohort::runtime::ugv
