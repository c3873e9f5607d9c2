#include "cohort/runtime/ugv/speed_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const SpeedArbiterConfig& c, std::string* error) {
  ConfigCheck check("speed_arbiter", error);
  check.positive("max_speed_mps", c.max_speed_mps);
  return check.ok();
}

std::optional<SpeedArbiter> SpeedArbiter::create(const SpeedArbiterConfig& config, std::string* error) {
  if (!validate(config, error)) return std::nullopt;
  return SpeedArbiter(config);
}

void SpeedArbiter::clear() {
  lowest_mps_ = 0.0;
  winner_index_ = -1;
  winner_ = Label();
  accepted_ = 0;
  ignored_ = 0;
}

bool SpeedArbiter::vote(std::string_view voter, double speed_mps) {
  if (std::isnan(speed_mps)) {
    ++ignored_;
    return false;
  }
  // Strictly lower replaces: on a tie the earlier vote keeps the win.
  if (accepted_ == 0 || speed_mps < lowest_mps_) {
    lowest_mps_ = speed_mps;
    winner_index_ = static_cast<int>(accepted_);
    winner_.assign(voter);
  }
  ++accepted_;
  return true;
}

SpeedDecision SpeedArbiter::decide() const {
  SpeedDecision out;
  if (accepted_ == 0) return out;
  out.no_votes = false;
  out.raw_vote_mps = lowest_mps_;
  out.winner_index = winner_index_;
  out.winner = winner_;
  out.speed_mps = lowest_mps_;
  if (out.speed_mps < 0.0) {
    out.speed_mps = 0.0;
    out.clipped = true;
  } else if (out.speed_mps > config_.max_speed_mps) {
    out.speed_mps = config_.max_speed_mps;
    out.clipped = true;
  }
  return out;
}

}  // namespace cohort::runtime::ugv
