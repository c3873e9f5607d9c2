#pragma once
/// teleautonomy-steer: the operator as one of a UGV's behaviors (report, section 3):
/// while the operator holds the joystick, a vote to steer the way it is pushed. The
/// push's length is the speed's business (teleautonomy_speed.hpp); the steering vote
/// is a full one whatever the length, as a Hummer's operator gives a heading.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/votes.hpp"

#include <string>

namespace cohort::runtime::ugv {

class TurnArbiter;

struct TeleautonomySteerConfig {
  double weight = 1.0;      ///< The behavior's vote weight, >= 0 (give it more than the goal's to lead).
  double sigma_rad = 0.25;  ///< Spread of its Gaussian vote, >= 0.
};

/// weight and sigma_rad finite and >= 0. Messages name "teleautonomy_steer.<param> = <value>".
bool validate(const TeleautonomySteerConfig& config, std::string* error);

struct TeleautonomySteerResult {
  bool votes = false;              ///< The joystick is held and pushed (a direction): a vote is cast.
  double push_direction_rad = 0.0; ///< World direction of the push.
  double steer_rad = 0.0;          ///< clip(wrap(push direction - heading), +-max_steer); + left.
  bool input_valid = true;         ///< False for a non-finite pose or push: no vote.
  GaussianVote vote;               ///< Centre steer_rad, value 1, the config's weight and sigma.
};

/// Released, or held at the centre (a zero push): no vote. Pure.
TeleautonomySteerResult teleautonomy_steer(const TeleautonomySteerConfig& config, const Pose2& robot,
                                           const Teleautonomy& input, double max_steer_rad);

/// The same with the arbiter's limit, and casts the vote when there is one.
TeleautonomySteerResult teleautonomy_steer(const TeleautonomySteerConfig& config, const Pose2& robot,
                                           const Teleautonomy& input, TurnArbiter& arbiter);

}  // namespace cohort::runtime::ugv
