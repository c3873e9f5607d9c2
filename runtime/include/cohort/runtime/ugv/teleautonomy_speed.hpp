#pragma once
/// teleautonomy-speed: while the operator holds the joystick, a UGV's speed vote is
/// the push's length times a full-push speed (report, section 3.2: the Hummer's
/// operator commands a speed). The speed arbiter takes the lowest vote, so the
/// operator slows the vehicle or stops it (a push of 0) and can drive it up to the
/// other behaviors' speeds; with no goal (a TELOP step) the joystick sets the speed.

#include "cohort/runtime/perception.hpp"

#include <string>

namespace cohort::runtime::ugv {

class SpeedArbiter;

/// A full push asks for 10 mph (4.4704 m/s): the same full scale as mlab's `joystick
/// heading DEG speed MPH` (mlab's kJoystickFullScaleMph), so a vehicle is asked for the
/// speed its operator gave.
inline constexpr double kTeleautonomyFullSpeedMps = 10.0 * 0.44704;

struct TeleautonomySpeedConfig {
  double full_speed_mps = kTeleautonomyFullSpeedMps;  ///< The vote at a full push, > 0.
};

/// full_speed_mps finite and > 0. Messages name "teleautonomy_speed.<param> = <value>".
bool validate(const TeleautonomySpeedConfig& config, std::string* error);

struct TeleautonomySpeedResult {
  bool votes = false;           ///< The joystick is held: a vote is cast.
  double speed_vote_mps = 0.0;  ///< min(|push|, 1) * full_speed_mps, clipped to [0, max].
  bool input_valid = true;      ///< False for a non-finite push while held: the vote is 0 (stop).
};

/// Released: no vote. Pure.
TeleautonomySpeedResult teleautonomy_speed(const TeleautonomySpeedConfig& config, const Teleautonomy& input,
                                           double max_speed_mps);

/// The same with the arbiter's max speed, and casts the vote as "teleautonomy_speed".
TeleautonomySpeedResult teleautonomy_speed(const TeleautonomySpeedConfig& config, const Teleautonomy& input,
                                           SpeedArbiter& arbiter);

}  // namespace cohort::runtime::ugv
