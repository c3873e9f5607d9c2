#include "cohort/runtime/ugv/teleautonomy_speed.hpp"

#include "cohort/runtime/ugv/speed_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const TeleautonomySpeedConfig& c, std::string* error) {
  ConfigCheck check("teleautonomy_speed", error);
  check.positive("full_speed_mps", c.full_speed_mps);
  return check.ok();
}

TeleautonomySpeedResult teleautonomy_speed(const TeleautonomySpeedConfig& c, const Teleautonomy& input,
                                           double max_speed_mps) {
  TeleautonomySpeedResult out;
  if (!input.active) return out;
  out.votes = true;
  if (!is_finite(input.vector) || !std::isfinite(c.full_speed_mps) || std::isnan(max_speed_mps)) {
    out.input_valid = false;
    return out;
  }
  const double push = std::min(input.vector.norm(), 1.0);
  out.speed_vote_mps = std::clamp(push * c.full_speed_mps, 0.0, std::max(max_speed_mps, 0.0));
  return out;
}

TeleautonomySpeedResult teleautonomy_speed(const TeleautonomySpeedConfig& c, const Teleautonomy& input,
                                           SpeedArbiter& arbiter) {
  const TeleautonomySpeedResult out = teleautonomy_speed(c, input, arbiter.max_speed_mps());
  if (out.votes) arbiter.vote("teleautonomy_speed", out.speed_vote_mps);
  return out;
}

}  // namespace cohort::runtime::ugv
