#pragma once
/// The UGV turn arbiter (report, section 2.4; DAMN): behaviors vote over a fixed set
/// of steering arcs each cycle, the arbiter sums the weighted votes and steers for
/// the arc with the most. Fixed-capacity storage: voting and deciding never allocate
/// or throw.

#include "cohort/runtime/ugv/steering_arcs.hpp"
#include "cohort/runtime/ugv/votes.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace cohort::runtime::ugv {

/// Totals within this of the best count as tied (absorbs summation-order rounding).
inline constexpr double kTurnTieTolerance = 1e-9;

struct TurnArbiterConfig {
  int arc_count = 30;                         ///< 2..kMaxArcs; the report's 30.
  double max_steer_rad = kHummerMaxSteerRad;  ///< In (0, pi/2); 32 degrees, the Hummer's limit.
  /// Sigma, in arcs, of the Gaussian the summed votes are smoothed with before the
  /// peak is picked; 0 turns smoothing off. 1 (DAMN smoothed too): a lone spike is
  /// damped and the chosen arc keeps a margin from vetoed neighbours, while a
  /// broad peak barely moves.
  double smoothing_sigma_arcs = 1.0;
  /// Refine the winning arc by a parabola through it and its two neighbours (as
  /// DAMN did). On by default: with an even arc count (the report's 30) there is no
  /// straight-ahead arc, and without it a vehicle asked to go straight would steer
  /// +-1.1 degrees.
  bool interpolate_peak = true;
};

/// arc_count in [2, kMaxArcs], max_steer_rad in (0, pi/2), smoothing_sigma_arcs
/// finite and >= 0. Messages name "turn_arbiter.<param> = <value>".
bool validate(const TurnArbiterConfig& config, std::string* error);

/// What the arbiter chose.
struct TurnDecision {
  double steer_rad = 0.0;     ///< Egocentric front-wheel angle, + left; within the arcs' limits.
  std::size_t arc_index = 0;  ///< The winning arc (without votes: the straight-ahead arc).
  double vote = 0.0;          ///< The total the pick was made on (smoothed when smoothing is on).
  double raw_vote = 0.0;      ///< The unsmoothed weighted sum at the winning arc.
  bool no_votes = true;       ///< No vote accepted since clear(): steer_rad is exactly 0.
};

class TurnArbiter {
 public:
  /// The defaults (always valid).
  TurnArbiter();
  /// The arbiter for `config`, or nullopt with `error` filled when it is invalid.
  static std::optional<TurnArbiter> create(const TurnArbiterConfig& config, std::string* error);

  const SteeringArcs& arcs() const { return arcs_; }
  const TurnArbiterConfig& config() const { return config_; }

  /// Starts a cycle: forgets every vote and resets the counters.
  void clear();

  /// Gaussian vote (see GaussianVote). Ignored (and counted in ignored_values())
  /// when value is NaN, or centre, sigma or weight is not finite, or weight < 0.
  /// A value outside [-1, 1] is clipped. Returns true when the vote was taken.
  bool vote_gaussian(double centre_rad, double value, double sigma_rad, double weight);
  bool vote(const GaussianVote& v) { return vote_gaussian(v.centre_rad, v.value, v.sigma_rad, v.weight); }

  /// One value per arc, times `weight`. The whole call is ignored (one count) when
  /// the size differs from arcs().count() or weight is not finite or negative; a
  /// NaN entry alone is skipped (one count each). Returns true when any entry was taken.
  bool vote_arcs(std::span<const double> per_arc, double weight);
  bool vote(const ArcVotes& v) { return vote_arcs(v.view(), v.weight); }

  /// Vote calls taken since clear().
  std::size_t accepted_votes() const { return accepted_; }
  /// Calls or entries ignored since clear() (NaN values, bad weights, wrong sizes).
  std::size_t ignored_values() const { return ignored_; }
  /// The weighted sums, one per arc.
  std::span<const double> totals() const { return {totals_.data(), arcs_.count()}; }

  /// Picks the arc with the most votes: smoothing (if on), then the best total;
  /// ties (within kTurnTieTolerance) go to the smallest |angle|, then to the left
  /// arc; then the parabolic refinement (if on; not at the outermost arcs). Without
  /// votes: straight ahead, no_votes set.
  TurnDecision decide() const;

 private:
  explicit TurnArbiter(const TurnArbiterConfig& config);

  TurnArbiterConfig config_;
  SteeringArcs arcs_;
  std::array<double, kMaxArcs> totals_{};
  std::array<double, kMaxArcs> kernel_{};  // kernel_[d]: smoothing weight at d arcs away.
  std::size_t kernel_radius_ = 0;          // 0: smoothing off.
  std::array<double, kMaxArcs> inverse_norm_{};  // 1 / (kernel weights present at arc k).
  std::size_t accepted_ = 0;
  std::size_t ignored_ = 0;
};

}  // namespace cohort::runtime::ugv
