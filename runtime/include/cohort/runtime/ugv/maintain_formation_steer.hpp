#pragma once
/// maintain-formation-steer (report, section 2.4.1): the UGV behavior that keeps a
/// vehicle on its formation axis by steering alone, turning toward the axis by an
/// amount that grows with the lateral error and lining up with it on arrival.
///
/// Signs (Cohort: headings CCW from +x, steering + = left): HeadingCorrection is +
/// when the robot is LEFT of the axis, and DesiredHeading = Fdir - HeadingCorrection
/// then points right of Fdir, toward the axis. SteerVote = DesiredHeading - Rdir is
/// + for a left turn. The report states "positive = right turn" for the same
/// formulas, i.e. clockwise-positive (compass) angles; in that convention its
/// DesiredHeading formula would turn a left-of-axis robot away from the axis, so the
/// report's formulas hold as written only counter-clockwise, which is what we use.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/ugv/votes.hpp"

#include <string>

namespace cohort::runtime::ugv {

class TurnArbiter;

/// Lateral zones, by distance from the formation axis (Figure 10, right).
struct FormationSteerConfig {
  double dead_zone_m = 1.0;          ///< Outer edge of the dead zone (no correction within), >= 0.
  double controlled_zone_m = 8.0;    ///< Outer edge of the controlled zone; beyond, ballistic. > dead_zone_m.
  double stopped_speed_mps = 0.05;   ///< The formation counts as stopped at or below this speed, >= 0.
  double weight = 1.0;               ///< The behavior's vote weight, >= 0.
  double sigma_rad = 0.25;           ///< Spread of its Gaussian vote (about 14 degrees), >= 0.
};

/// Zones as for the speed behavior (dead_zone_m >= 0, controlled_zone_m >
/// dead_zone_m), stopped_speed_mps, weight and sigma_rad >= 0, all finite.
/// Messages name "maintain_formation_steer.<param> = <value>".
bool validate(const FormationSteerConfig& config, std::string* error);

struct FormationSteerInput {
  Pose2 robot;                               ///< Rpos, Rdir (world).
  Vec2 formation_position_m = Vec2::Zero();  ///< Fpos (world).
  double formation_heading_rad = 0.0;        ///< Fdir (world).
  double formation_speed_mps = 1.0;          ///< How fast the formation moves (stopped: see config).
};

struct FormationSteerResult {
  double steer_rad = 0.0;               ///< SteerVote: wrapped to [-pi, pi), clipped to +-max_steer; + left.
  double desired_heading_rad = 0.0;     ///< DesiredHeading (world), wrapped to [-pi, pi).
  double heading_correction_rad = 0.0;  ///< HeadingCorrection in [-pi/2, pi/2]; + when left of the axis.
  double lateral_offset_m = 0.0;        ///< Distance from the axis line, + when the robot is left of it.
  bool formation_stopped = false;       ///< The stopped-formation case was used.
  bool input_valid = true;              ///< False for non-finite inputs: steer 0, vote weight 0.
  GaussianVote vote;                    ///< Centre steer_rad, value 1, the config's weight and sigma.
};

/// HeadingCorrection for lateral offset `lateral_m` (+ = robot left of the axis):
/// sign(lateral) * pi/2 * zone_ramp(|lateral|, dead_zone_m, controlled_zone_m).
/// NaN gives 0.
double formation_heading_correction_rad(const FormationSteerConfig& config, double lateral_m);

/// Formation moving: DesiredHeading = Fdir - HeadingCorrection. Stopped
/// (formation_speed_mps <= stopped_speed_mps): DesiredHeading = direction of
/// Fpos - Rpos (Rdir when the robot is exactly at Fpos, so it does not turn).
/// SteerVote = wrap(DesiredHeading - Rdir) to [-pi, pi), clipped to
/// +-max_steer_rad. Pure: casts nothing.
FormationSteerResult maintain_formation_steer(const FormationSteerConfig& config, const FormationSteerInput& input,
                                              double max_steer_rad);

/// The same with the arbiter's steering limit, and casts the Gaussian vote on
/// `arbiter` (not when the input is invalid).
FormationSteerResult maintain_formation_steer(const FormationSteerConfig& config, const FormationSteerInput& input,
                                              TurnArbiter& arbiter);

}  // namespace cohort::runtime::ugv
