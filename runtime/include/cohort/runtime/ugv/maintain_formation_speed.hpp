#pragma once
/// maintain-formation-speed (report, section 2.4.1): the UGV behavior that keeps a
/// vehicle at its station fore and aft by speed alone. It speeds up when behind,
/// slows when ahead, and never turns around.

#include "cohort/runtime/geometry.hpp"

#include <string>

namespace cohort::runtime::ugv {

class SpeedArbiter;

/// What the speed correction is added to.
enum class FormationSpeedBase : unsigned char {
  /// Rmag, the robot's own speed: the report's SpeedVote = Rmag + DeltaSpeed * SpeedGain.
  /// Applied every cycle this integrates the position error into the speed, and
  /// nothing damps it: a follower swings fore and aft about its station.
  robot_speed,
  /// The formation's speed instead: SpeedVote = Fmag + DeltaSpeed * SpeedGain, a
  /// proportional correction that settles at the dead zone's edge. Not in the report.
  formation_speed,
};

/// Fore-aft zones, by distance along the formation axis from Fpos (Figure 10).
struct FormationSpeedConfig {
  double dead_zone_m = 2.0;        ///< Outer edge of the dead zone (DeltaSpeed 0 within), >= 0.
  double controlled_zone_m = 10.0; ///< Outer edge of the controlled zone; beyond it, ballistic. > dead_zone_m.
  double speed_gain_mps = 1.0;     ///< SpeedGain: speed change at |DeltaSpeed| = 1, m/s, >= 0.
  FormationSpeedBase base = FormationSpeedBase::robot_speed;  ///< The report's, by default.
};

/// dead_zone_m >= 0, controlled_zone_m > dead_zone_m, speed_gain_mps >= 0 (all
/// finite). Messages name "maintain_formation_speed.<param> = <value>".
bool validate(const FormationSpeedConfig& config, std::string* error);

struct FormationSpeedInput {
  Pose2 robot;                      ///< Rpos, Rdir (world).
  double robot_speed_mps = 0.0;     ///< Rmag.
  Vec2 formation_position_m = Vec2::Zero();  ///< Fpos (world).
  double formation_heading_rad = 0.0;        ///< Fdir (world, CCW from +x).
  double formation_speed_mps = 0.0;          ///< Fmag; read only with FormationSpeedBase::formation_speed.
};

struct FormationSpeedResult {
  double speed_vote_mps = 0.0;  ///< SpeedVote, clipped to [0, max_speed_mps].
  double delta_speed = 0.0;     ///< DeltaSpeed in [-1, 1]: + speed up (robot behind).
  double along_axis_m = 0.0;    ///< (Fpos - Rpos) . unit(Fdir): + when the robot is behind.
  bool input_valid = true;      ///< False for non-finite inputs: then the vote is 0 (stop).
};

/// DeltaSpeed for along-axis distance `along_axis_m` (+ = robot behind):
/// sign(along) * zone_ramp(|along|, dead_zone_m, controlled_zone_m), i.e. 0 at or
/// inside the dead zone, linear 0..1 across the controlled zone, 1 at and beyond
/// its outer edge. NaN gives 0.
double formation_delta_speed(const FormationSpeedConfig& config, double along_axis_m);

/// SpeedVote = Rmag + DeltaSpeed * SpeedGain (Fmag instead of Rmag with
/// FormationSpeedBase::formation_speed), clipped to [0, max_speed_mps].
/// Pure: casts nothing.
FormationSpeedResult maintain_formation_speed(const FormationSpeedConfig& config, const FormationSpeedInput& input,
                                              double max_speed_mps);

/// The same, with the arbiter's max speed, and casts the vote on `arbiter` as
/// "maintain_formation_speed".
FormationSpeedResult maintain_formation_speed(const FormationSpeedConfig& config, const FormationSpeedInput& input,
                                              SpeedArbiter& arbiter);

}  // namespace cohort::runtime::ugv
