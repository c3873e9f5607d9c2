#include "cohort/runtime/ugv/hold_steer.hpp"

#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const HoldSteerConfig& c, std::string* error) {
  ConfigCheck check("hold_steer", error);
  check.non_negative("weight", c.weight);
  check.non_negative("sigma_rad", c.sigma_rad);
  return check.ok();
}

HoldSteerResult hold_steer(const HoldSteerConfig& c, double current_steer_rad, double max_steer_rad) {
  HoldSteerResult out;
  if (!std::isfinite(current_steer_rad) || std::isnan(max_steer_rad)) {
    out.input_valid = false;
    out.vote = GaussianVote{0.0, 0.0, c.sigma_rad, 0.0};
    return out;
  }
  const double limit = std::max(max_steer_rad, 0.0);
  out.steer_rad = std::clamp(current_steer_rad, -limit, limit);
  out.vote = GaussianVote{out.steer_rad, 1.0, c.sigma_rad, c.weight};
  return out;
}

HoldSteerResult hold_steer(const HoldSteerConfig& c, double current_steer_rad, TurnArbiter& arbiter) {
  const HoldSteerResult out = hold_steer(c, current_steer_rad, arbiter.arcs().max_steer_rad());
  if (out.input_valid) arbiter.vote(out.vote);
  return out;
}

}  // namespace cohort::runtime::ugv
