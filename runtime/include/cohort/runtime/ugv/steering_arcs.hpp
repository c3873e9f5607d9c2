#pragma once
/// The fixed set of egocentric steering angles the UGV turn arbiter votes over
/// (report, section 2.4: 30 discrete angles for the front wheels).
///
/// Sign convention: + is a LEFT turn (counter-clockwise), as everywhere in Cohort.
/// Arc 0 is the hardest right turn, arc count-1 the hardest left.

#include <array>
#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>

namespace cohort::runtime::ugv {

/// Most arcs an arbiter can hold; storage is fixed at this size.
inline constexpr std::size_t kMaxArcs = 64;

/// The Hummer's front-wheel limit: 32 degrees either way, in radians.
inline constexpr double kHummerMaxSteerRad = 32.0 * std::numbers::pi / 180.0;

struct SteeringArcsConfig {
  int arc_count = 30;                         ///< Number of arcs, 2..kMaxArcs (the report: 30).
  double max_steer_rad = kHummerMaxSteerRad;  ///< Outermost arc, each side; in (0, pi/2).
};

/// Checks arc_count in [2, kMaxArcs] and max_steer_rad in (0, pi/2) (tan must stay
/// finite). On failure fills `error` (if not null) with "<owner>.<param> = <value>: ..."
/// and returns false. `owner` names the config in the message.
bool validate(const SteeringArcsConfig& config, std::string* error, std::string_view owner = "steering_arcs");

/// N angles evenly spaced over [-max_steer_rad, +max_steer_rad], both ends included.
/// Symmetric bit for bit: angle(k) == -angle(N-1-k).
class SteeringArcs {
 public:
  /// The defaults: 30 arcs over +-32 degrees.
  SteeringArcs();
  /// Precondition: validate(config) is true. An invalid config is not used: the
  /// arcs fall back to the defaults (call validate first to get the reason).
  explicit SteeringArcs(const SteeringArcsConfig& config);

  std::size_t count() const { return count_; }
  double max_steer_rad() const { return max_steer_rad_; }
  /// Angle between neighbouring arcs, radians.
  double spacing_rad() const { return spacing_rad_; }
  /// Angle of arc `k`, radians, + left. Precondition: k < count().
  double angle_rad(std::size_t k) const { return angles_[k]; }
  /// tan(angle_rad(k)), kept so a path's curvature tan(delta) / L costs a division.
  double tan_angle(std::size_t k) const { return tans_[k]; }
  /// The arc nearest `angle_rad` (clipped to the range first); on an exact tie the
  /// left one. NaN gives the straight-ahead arc.
  std::size_t nearest(double angle_rad) const;
  /// The arc nearest straight ahead (with an even count, the left of the middle two).
  std::size_t straight_index() const { return count_ / 2; }
  /// `angle_rad` clipped to [-max_steer_rad, +max_steer_rad]; NaN gives 0.
  double clip(double angle_rad) const;

 private:
  std::size_t count_;
  double max_steer_rad_;
  double spacing_rad_;
  std::array<double, kMaxArcs> angles_{};
  std::array<double, kMaxArcs> tans_{};
};

}  // namespace cohort::runtime::ugv
