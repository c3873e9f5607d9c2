#include "cohort/runtime/ugv/teleautonomy_steer.hpp"

#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {

bool validate(const TeleautonomySteerConfig& c, std::string* error) {
  ConfigCheck check("teleautonomy_steer", error);
  check.non_negative("weight", c.weight);
  check.non_negative("sigma_rad", c.sigma_rad);
  return check.ok();
}

TeleautonomySteerResult teleautonomy_steer(const TeleautonomySteerConfig& c, const Pose2& robot,
                                           const Teleautonomy& input, double max_steer_rad) {
  TeleautonomySteerResult out;
  out.vote = GaussianVote{0.0, 0.0, c.sigma_rad, 0.0};
  if (!input.active) return out;
  if (!is_finite(input.vector) || !is_finite(robot.position_m) || !std::isfinite(robot.heading_rad) ||
      std::isnan(max_steer_rad)) {
    out.input_valid = false;
    return out;
  }
  if (input.vector.x() == 0.0 && input.vector.y() == 0.0) return out;
  const double limit = std::max(max_steer_rad, 0.0);
  out.votes = true;
  out.push_direction_rad = direction_of(input.vector);
  out.steer_rad = std::clamp(wrap_angle(out.push_direction_rad - robot.heading_rad), -limit, limit);
  out.vote = GaussianVote{out.steer_rad, 1.0, c.sigma_rad, c.weight};
  return out;
}

TeleautonomySteerResult teleautonomy_steer(const TeleautonomySteerConfig& c, const Pose2& robot,
                                           const Teleautonomy& input, TurnArbiter& arbiter) {
  const TeleautonomySteerResult out = teleautonomy_steer(c, robot, input, arbiter.arcs().max_steer_rad());
  if (out.votes) arbiter.vote(out.vote);
  return out;
}

}  // namespace cohort::runtime::ugv
