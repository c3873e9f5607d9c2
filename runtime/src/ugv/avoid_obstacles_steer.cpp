#include "cohort/runtime/ugv/avoid_obstacles_steer.hpp"

#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::runtime::ugv {

bool validate(const AvoidObstaclesSteerConfig& c, std::string* error) {
  if (!validate(c.vehicle, error, "avoid_obstacles_steer.vehicle")) return false;
  ConfigCheck check("avoid_obstacles_steer", error);
  check.non_negative("margin_m", c.margin_m);
  check.positive("lookahead_m", c.lookahead_m);
  check.non_negative("weight", c.weight);
  return check.ok();
}

AvoidObstaclesSteerResult avoid_obstacles_steer(const AvoidObstaclesSteerConfig& c, const Pose2& robot,
                                                std::span<const ObstacleReading> obstacles,
                                                const SteeringArcs& arcs) {
  AvoidObstaclesSteerResult out;
  const std::size_t n = arcs.count();
  out.votes.count = n;
  out.votes.weight = c.weight;
  std::fill_n(out.contact_m.begin(), n, c.lookahead_m);
  // A robot with no valid heading cannot place anything in its own frame: an
  // all-zero vote, and every reading counted as ignored.
  if (!std::isfinite(robot.heading_rad)) {
    out.ignored_obstacles = obstacles.size();
    return out;
  }
  const EgocentricFrame to_robot(robot.heading_rad);
  std::array<double, kMaxArcs> curvature;
  for (std::size_t k = 0; k < n; ++k) curvature[k] = arcs.tan_angle(k) / c.vehicle.wheelbase_m;

  // Obstacles are taken nearest first (in chunks, so any number fits on the stack):
  // once an arc has a near contact, farther obstacles are rejected for it by
  // first_contact_m's reach test before any trigonometry.
  struct Candidate {
    Vec2 p;            // robot frame
    double clearance;  // obstacle radius + half width + margin
    double nearest;    // |p| - clearance: no contact on any path before this
  };
  std::array<Candidate, 128> candidates;
  for (std::size_t begin = 0; begin < obstacles.size(); begin += candidates.size()) {
    const std::size_t end = std::min(obstacles.size(), begin + candidates.size());
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const ObstacleReading& ob = obstacles[i];
      if (!is_finite(ob.offset_m) || !std::isfinite(ob.radius_m)) {
        ++out.ignored_obstacles;
        continue;
      }
      const Vec2 p = to_robot(ob.offset_m);
      const double clearance =
          held_clearance_m(p.norm(), std::max(ob.radius_m, 0.0) + c.vehicle.half_width_m, c.margin_m);
      // No path of lookahead_m length reaches a disc farther than that.
      const double nearest = p.norm() - clearance;
      if (nearest > c.lookahead_m) continue;
      candidates[count++] = {p, clearance, nearest};
    }
    std::sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(count),
              [](const Candidate& a, const Candidate& b) { return a.nearest < b.nearest; });
    for (std::size_t i = 0; i < count; ++i) {
      const Vec2& p = candidates[i].p;
      const double clearance = candidates[i].clearance;
      // The path circle of curvature k passes within the clearance of p exactly when
      // k is in [2 (p_y - c) / D, 2 (p_y + c) / D], D = |p|^2 - c^2 (from
      // (|rho| - c)^2 <= |p - C|^2 <= (|rho| + c)^2 with C = (0, 1/k)). Arcs outside
      // cannot touch it; the bounds are widened a little so that rounding leaves the
      // decision at the edge to first_contact_m. D <= 0 (robot inside the clearance,
      // only when it is over the obstacle's centre) touches on every arc.
      const double dd = p.squaredNorm() - clearance * clearance;
      double k_lo = -std::numeric_limits<double>::infinity(), k_hi = std::numeric_limits<double>::infinity();
      if (dd > 0.0) {
        const double slack = 1e-9 * (std::fabs(p.y()) + clearance) / dd + 1e-12;
        k_lo = 2.0 * (p.y() - clearance) / dd - slack;
        k_hi = 2.0 * (p.y() + clearance) / dd + slack;
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (curvature[k] < k_lo || curvature[k] > k_hi || candidates[i].nearest >= out.contact_m[k]) continue;
        // Only a contact nearer than this arc's nearest so far matters.
        const std::optional<double> s = first_contact_m(curvature[k], p, clearance, out.contact_m[k]);
        if (s && *s < out.contact_m[k]) out.contact_m[k] = *s;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double s = out.contact_m[k];
    if (s < c.lookahead_m) {
      out.votes.values[k] = -(1.0 - s / c.lookahead_m);
      ++out.blocked_arcs;
    }
  }
  return out;
}

AvoidObstaclesSteerResult avoid_obstacles_steer(const AvoidObstaclesSteerConfig& c, const Pose2& robot,
                                                std::span<const ObstacleReading> obstacles, TurnArbiter& arbiter) {
  AvoidObstaclesSteerResult out = avoid_obstacles_steer(c, robot, obstacles, arbiter.arcs());
  arbiter.vote(out.votes);
  return out;
}

}  // namespace cohort::runtime::ugv
