#pragma once
/// The UGV speed arbiter (report, section 2.4): behaviors vote a forward speed each
/// cycle and the lowest vote wins. Keeps only the running minimum, so voting never
/// allocates or throws.

#include "cohort/runtime/label.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace cohort::runtime::ugv {

struct SpeedArbiterConfig {
  double max_speed_mps = 5.0;  ///< The vehicle's top speed for the mission, > 0 (5 m/s = 11 mph).
};

/// max_speed_mps finite and > 0. Messages name "speed_arbiter.<param> = <value>".
bool validate(const SpeedArbiterConfig& config, std::string* error);

/// What the arbiter chose.
struct SpeedDecision {
  double speed_mps = 0.0;      ///< The lowest vote clipped to [0, max_speed_mps]; 0 without votes.
  double raw_vote_mps = 0.0;   ///< The lowest vote before clipping (0 without votes).
  bool clipped = false;        ///< The lowest vote was outside [0, max_speed_mps].
  bool no_votes = true;        ///< No vote taken since clear(): stop.
  int winner_index = -1;       ///< Position of the winning vote in this cycle's order; -1 without votes.
  Label winner;                ///< Name the winner voted with (cut to Label::kMaxLength).
};

class SpeedArbiter {
 public:
  /// The defaults (always valid).
  SpeedArbiter() = default;
  /// The arbiter for `config`, or nullopt with `error` filled when it is invalid.
  static std::optional<SpeedArbiter> create(const SpeedArbiterConfig& config, std::string* error);

  const SpeedArbiterConfig& config() const { return config_; }
  double max_speed_mps() const { return config_.max_speed_mps; }

  /// Starts a cycle: forgets every vote.
  void clear();
  /// A speed vote, m/s, from `voter`. NaN is ignored (counted); infinities and
  /// negative speeds are taken and clipped when deciding. On a tie the earlier
  /// vote keeps the win. Returns true when the vote was taken.
  bool vote(std::string_view voter, double speed_mps);

  std::size_t accepted_votes() const { return accepted_; }
  std::size_t ignored_values() const { return ignored_; }

  /// The lowest vote, clipped; without votes 0 (stop) and no_votes set.
  SpeedDecision decide() const;

 private:
  explicit SpeedArbiter(const SpeedArbiterConfig& config) : config_(config) {}

  SpeedArbiterConfig config_;
  double lowest_mps_ = 0.0;
  int winner_index_ = -1;
  Label winner_;
  std::size_t accepted_ = 0;
  std::size_t ignored_ = 0;
};

}  // namespace cohort::runtime::ugv
